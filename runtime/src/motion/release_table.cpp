// SPDX-License-Identifier: MIT
#include "dactyl/motion/release_table.h"

namespace dactyl {

bool ReleaseTable::IsSkipped(std::string_view from, std::string_view to) const {
  return skipped_.count(Pair(std::string(from), std::string(to))) > 0;
}

void ReleaseTable::SetSkipped(const std::string& from, const std::string& to, bool skip) {
  if (skip) {
    skipped_.insert(Pair(from, to));
  } else {
    skipped_.erase(Pair(from, to));
  }
}

}  // namespace dactyl
