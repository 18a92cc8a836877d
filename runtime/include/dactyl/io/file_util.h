// SPDX-License-Identifier: MIT
// Reading whole files and writing them atomically: every file Dactyl writes
// (alphabets, images, exports) goes through WriteFileAtomic.
#ifndef DACTYL_IO_FILE_UTIL_H_
#define DACTYL_IO_FILE_UTIL_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "dactyl/problem.h"

namespace dactyl {

// Largest file the loaders read (a gesture file is a few kilobytes).
inline constexpr size_t kMaxFileBytes = 64u << 20;

// Reads `path` into `out`; on failure (including a file larger than
// `max_bytes`, and anything but a regular file: a FIFO or a device is
// refused without waiting for a writer) adds an error naming the path.
// When `missing` is given, a file that does not exist sets it and adds no
// problem, so a caller can tell "not there" from "there but unreadable".
bool ReadFile(const std::string& path, std::string* out, Problems* problems,
              size_t max_bytes = kMaxFileBytes, bool* missing = nullptr);

// What a file held when it was read: enough to tell later whether it has
// changed since (another program wrote it).
struct FileStamp {
  bool exists = false;
  uint64_t size = 0;
  uint64_t hash = 0;  // FNV-1a of the bytes.
  bool operator==(const FileStamp& o) const {
    return exists == o.exists && size == o.size && hash == o.hash;
  }
  bool operator!=(const FileStamp& o) const { return !(*this == o); }
};
// The stamp of a file holding `content`.
FileStamp StampOf(std::string_view content);
// The stamp of `path` now: exists == false when it is missing. A file that
// exists but cannot be read gets a stamp that matches no content.
FileStamp StampFile(const std::string& path, size_t max_bytes = kMaxFileBytes);

// Writes `content` to a temporary file beside `path`, flushes it to disk and
// renames it over `path`: readers see the old file or the new one, never a
// part. Problems name the path. An existing file keeps its mode and (where
// the process may set it) its owner; a read-only file is refused; a
// symbolic link is written through (its target replaced) only when the
// target lies in the link's own folder or below it, and refused otherwise.
Problems WriteFileAtomic(const std::string& path, const std::string& content);

// As WriteFileAtomic, but leaves `path` untouched when it already holds
// exactly `content`. `written` tells whether it wrote.
Problems WriteFileIfChanged(const std::string& path, const std::string& content, bool* written);

// `dir` + "/" + `name` (no separator added when dir is empty).
std::string JoinPath(const std::string& dir, const std::string& name);

// True when the file name `path` ends in `extension` (".bvh") and has
// something before it; the case does not count (".BVH" too, as a file
// from Windows may be named).
bool HasExtension(const std::string& path, const std::string& extension);

// The 1-based line of byte `offset` in `text`.
int LineOfOffset(const std::string& text, size_t offset);

}  // namespace dactyl

#endif  // DACTYL_IO_FILE_UTIL_H_
