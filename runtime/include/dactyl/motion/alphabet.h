// SPDX-License-Identifier: MIT
// Alphabet: the letters of one manual alphabet with their gestures, the
// timing settings and the release table.
#ifndef DACTYL_MOTION_ALPHABET_H_
#define DACTYL_MOTION_ALPHABET_H_

#include <string>
#include <string_view>
#include <vector>

#include "dactyl/motion/gesture.h"
#include "dactyl/motion/release_table.h"
#include "dactyl/motion/timing.h"

namespace dactyl {

enum class Handedness { kRight, kLeft };

// One letter: its name as written (one or more characters, "A", "CH", "Č"),
// the gesture file it comes from and the gesture itself.
struct Letter {
  std::string name;  // UTF-8, NFC.
  std::string file;  // File name inside the alphabet folder ("A.xml").
  Gesture gesture;
  bool loaded = false;  // False when the gesture file could not be read.
};

struct Alphabet {
  std::string name;      // "International manual alphabet".
  std::string language;  // BCP 47 tag, "en", "cs", ...
  Handedness handedness = Handedness::kRight;
  TimingSettings timing;
  std::string release_table_file = "release.xml";
  std::vector<Letter> letters;  // In manifest order.
  ReleaseTable release_table;
  // True when the release table's file exists but could not be read (or its
  // name is another file's): nothing may write over it.
  bool release_table_read_only = false;

  // Index of the letter named exactly `name`, or -1.
  int FindLetter(std::string_view name) const;
};

std::string_view HandednessName(Handedness h);  // "right" / "left"

// How many ordered pairs of loaded letters (the pairs that can be spelled
// and swept) the release table skips: the one count `dactyl check`,
// `dactyl release suggest` and the editor's release grid report.
struct ReleaseSkipShare {
  int pairs = 0;
  int skipped = 0;
  int partial = 0;  // Pairs with a partial release.
  double Percent() const { return pairs > 0 ? 100.0 * skipped / pairs : 0.0; }
};
ReleaseSkipShare CountSkippedReleases(const Alphabet& alphabet);

}  // namespace dactyl

#endif  // DACTYL_MOTION_ALPHABET_H_
