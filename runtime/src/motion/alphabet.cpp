// SPDX-License-Identifier: MIT
#include "dactyl/motion/alphabet.h"

namespace dactyl {

int Alphabet::FindLetter(std::string_view name) const {
  for (int i = 0; i < static_cast<int>(letters.size()); ++i) {
    if (letters[i].name == name) return i;
  }
  return -1;
}

std::string_view HandednessName(Handedness h) { return h == Handedness::kRight ? "right" : "left"; }

ReleaseSkipShare CountSkippedReleases(const Alphabet& alphabet) {
  ReleaseSkipShare share;
  int loaded = 0;
  for (const Letter& letter : alphabet.letters) loaded += letter.loaded;
  share.pairs = loaded * loaded;
  // Only pairs of letters the alphabet has and loaded count.
  auto counts = [&](const ReleaseTable::Pair& pair) {
    const int a = alphabet.FindLetter(pair.first), b = alphabet.FindLetter(pair.second);
    return a >= 0 && b >= 0 && alphabet.letters[a].loaded && alphabet.letters[b].loaded;
  };
  for (const ReleaseTable::Pair& pair : alphabet.release_table.skipped_pairs()) {
    share.skipped += counts(pair);
  }
  for (const auto& entry : alphabet.release_table.partial_pairs()) {
    share.partial += counts(entry.first);
  }
  return share;
}

}  // namespace dactyl
