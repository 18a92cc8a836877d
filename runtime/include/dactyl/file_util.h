// SPDX-License-Identifier: MIT
// Reading whole files and writing them atomically: every file Dactyl writes
// (alphabets, images, exports) goes through WriteFileAtomic.
#ifndef DACTYL_FILE_UTIL_H_
#define DACTYL_FILE_UTIL_H_

#include <cstddef>
#include <string>

#include "dactyl/problem.h"

namespace dactyl {

// Largest file the loaders read (a gesture file is a few kilobytes).
inline constexpr size_t kMaxFileBytes = 64u << 20;

// Reads `path` into `out`; on failure (including a file larger than
// `max_bytes`) adds an error naming the path.
bool ReadFile(const std::string& path, std::string* out, Problems* problems,
              size_t max_bytes = kMaxFileBytes);

// Writes `content` to a temporary file beside `path`, flushes it to disk and
// renames it over `path`: readers see the old file or the new one, never a
// part. Problems name the path.
Problems WriteFileAtomic(const std::string& path, const std::string& content);

// As WriteFileAtomic, but leaves `path` untouched when it already holds
// exactly `content`. `written` tells whether it wrote.
Problems WriteFileIfChanged(const std::string& path, const std::string& content,
                            bool* written);

// `dir` + "/" + `name` (no separator added when dir is empty).
std::string JoinPath(const std::string& dir, const std::string& name);

// The 1-based line of byte `offset` in `text`.
int LineOfOffset(const std::string& text, size_t offset);

}  // namespace dactyl

#endif  // DACTYL_FILE_UTIL_H_
