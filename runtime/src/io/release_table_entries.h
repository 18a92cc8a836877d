// SPDX-License-Identifier: MIT
// The entries of a release-table file with their lines, so that the
// alphabet loader can say where an unknown letter is named.
#ifndef DACTYL_SRC_IO_RELEASE_TABLE_ENTRIES_H_
#define DACTYL_SRC_IO_RELEASE_TABLE_ENTRIES_H_

#include <string>
#include <string_view>
#include <vector>

#include "dactyl/motion/release_table.h"
#include "dactyl/problem.h"

namespace dactyl::internal {

struct ReleaseEntry {
  std::string from;
  std::string to;
  TransitionKind kind = TransitionKind::kRelease;
  PartialRelease partial;  // For kPartial.
  int line = 0;
};

// Every well-formed entry; problems for the others (a bad <partial> is an
// error, and its pair plays the whole release). False when the file as a
// whole cannot be read.
bool ParseReleaseEntries(std::string_view xml, const std::string& path,
                         std::vector<ReleaseEntry>* entries, Problems* problems);

// Puts entry `e` into `table` under the names `from` and `to`.
void ApplyReleaseEntry(const ReleaseEntry& e, const std::string& from, const std::string& to,
                       ReleaseTable* table);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_IO_RELEASE_TABLE_ENTRIES_H_
