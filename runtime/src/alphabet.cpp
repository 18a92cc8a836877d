// SPDX-License-Identifier: MIT
#include "dactyl/alphabet.h"

namespace dactyl {

int Alphabet::FindLetter(std::string_view name) const {
  for (int i = 0; i < static_cast<int>(letters.size()); ++i) {
    if (letters[i].name == name) return i;
  }
  return -1;
}

std::string_view HandednessName(Handedness h) {
  return h == Handedness::kRight ? "right" : "left";
}

}  // namespace dactyl
