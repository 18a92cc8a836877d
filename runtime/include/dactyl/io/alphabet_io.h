// SPDX-License-Identifier: MIT
// Reading, checking and writing a whole alphabet folder:
//
//   alphabet.json   the manifest: name, language, handedness, timing,
//                   release-table file, letters -> gesture files
//   A.xml, ...      one gesture file per letter (gesture_io.h)
//   release.xml     the release table (release_table_io.h)
//
// docs/file-formats.md describes each file.
#ifndef DACTYL_IO_ALPHABET_IO_H_
#define DACTYL_IO_ALPHABET_IO_H_

#include <array>
#include <map>
#include <string>
#include <string_view>

#include "dactyl/io/file_util.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl {

inline constexpr const char* kManifestFileName = "alphabet.json";
// The largest manifest and release table read: far above any real alphabet
// (the bundled ones are 2 KB and 15 KB), far below what would take a loader
// gigabytes.
inline constexpr size_t kMaxManifestBytes = 1u << 20;
inline constexpr size_t kMaxReleaseTableBytes = 4u << 20;
// Problems listed for one file before the rest are summed up in one line.
inline constexpr size_t kMaxProblemsPerFile = 100;

// A timing setting of the manifest: its key, its name in the editor, the
// member it sets and the range a loaded value must lie in (inclusive).
struct TimingField {
  const char* key;    // "min_transition"
  const char* label;  // "Shortest transition"
  float TimingSettings::*member;
  double lo, hi;
  const char* unit;  // "s", "deg/s", "x hold"
};
inline constexpr size_t kTimingFieldCount = 9;
const std::array<TimingField, kTimingFieldCount>& TimingFields();

// Parses the manifest only (letters without gestures).
Result<Alphabet> ParseManifest(std::string_view json, const std::string& path);
std::string FormatManifest(const Alphabet& alphabet);

// Loads the manifest, every letter and the release table of folder `dir`.
// One bad letter does not stop the others from loading: it stays in the
// list with loaded == false and its problems are reported. Release-table
// entries name letters case-insensitively. The value is missing only when
// the manifest itself cannot be read. A release table that is missing is a
// warning (every release is played); one that exists but cannot be read is
// an error, and the alphabet's release_table_read_only keeps every writer
// off it. `stamps`, when given, receives the stamp of every file read (by
// file name; a missing table as not existing), taken from the very bytes
// that were parsed.
using FileStamps = std::map<std::string, FileStamp>;
Result<Alphabet> LoadAlphabet(const std::string& dir, FileStamps* stamps = nullptr);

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
// Nothing is written when two of the alphabet's files would be one (see
// CheckFileRoles); a read-only release table is left alone, with an error.
Problems SaveAlphabet(const std::string& dir, const Alphabet& alphabet,
                      SaveReport* report = nullptr);

// Writes only the alphabet's release table, under the same rules as
// SaveAlphabet (file roles checked first, a read-only table refused).
Problems SaveAlphabetReleaseTable(const std::string& dir, const Alphabet& alphabet,
                                  bool* written = nullptr);

// Errors for every file that would play two roles in `dir`: the release
// table named as the manifest, a letter's file that is the manifest, the
// release table or another letter's file (compared ignoring ASCII case, as
// Windows and macOS do), an unsafe file name.
Problems CheckFileRoles(const Alphabet& alphabet, const std::string& dir);

// Why `name`, with gesture file `file`, cannot be a letter of `alphabet`
// beside its letters other than letters[self]: an empty name, a control
// character, a name another letter has (case-insensitively), an unsafe
// file name, or a file that another letter or role already uses. "" when
// it can.
std::string LetterProblem(const Alphabet& alphabet, std::string_view name, std::string_view file,
                          int self = -1);

// True when `file` is a plain file name that stays inside its folder (no
// separators, not "." or "..", not empty).
bool IsSafeFileName(std::string_view file);

// True when Windows cannot create `file`: a reserved device name (CON,
// NUL, COM1, ...) with or without an extension, a name ending in a dot or a
// space, or one holding < > : " | ? *.
bool IsReservedOnWindows(std::string_view file);

// True when `text` holds a control character (U+0000-U+001F, U+007F-U+009F),
// which would forge lines when printed.
bool HasControlCharacter(std::string_view text);

}  // namespace dactyl

#endif  // DACTYL_IO_ALPHABET_IO_H_
