// SPDX-License-Identifier: MIT
// Reading, checking and writing a whole alphabet folder:
//
//   alphabet.json   the manifest: name, language, handedness, timing,
//                   release-table file, letters -> gesture files
//   A.xml, ...      one gesture file per letter (gesture_io.h)
//   release.xml     the release table (release_table_io.h)
//
// docs/file-formats.md describes each file.
#ifndef DACTYL_ALPHABET_IO_H_
#define DACTYL_ALPHABET_IO_H_

#include <string>
#include <string_view>

#include "dactyl/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl {

inline constexpr const char* kManifestFileName = "alphabet.json";

// Parses the manifest only (letters without gestures).
Result<Alphabet> ParseManifest(std::string_view json, const std::string& path);
std::string FormatManifest(const Alphabet& alphabet);

// Loads the manifest, every letter and the release table of folder `dir`.
// One bad letter does not stop the others from loading: it stays in the
// list with loaded == false and its problems are reported. Release-table
// entries name letters case-insensitively. The value is missing only when
// the manifest itself cannot be read.
Result<Alphabet> LoadAlphabet(const std::string& dir);

// Problems of a whole alphabet that no single file shows: no letters at
// all, letters whose gestures are identical. (Duplicate letters and files
// and release-table pairs naming unknown letters are found while loading,
// where their lines are known.) Paths in problems are inside `dir`.
Problems ValidateAlphabet(const Alphabet& alphabet, const std::string& dir);

// What SaveAlphabet did.
struct SaveReport {
  int files_written = 0;
  int files_unchanged = 0;
};

// Writes the manifest, every loaded letter and the release table into `dir`
// (created if missing), each atomically; unchanged files are not rewritten.
Problems SaveAlphabet(const std::string& dir, const Alphabet& alphabet,
                      SaveReport* report = nullptr);

// True when `file` is a plain file name that stays inside its folder (no
// separators, not "." or "..", not empty).
bool IsSafeFileName(std::string_view file);

}  // namespace dactyl

#endif  // DACTYL_ALPHABET_IO_H_
