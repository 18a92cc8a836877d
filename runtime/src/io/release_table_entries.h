// SPDX-License-Identifier: MIT
// The entries of a release-table file with their lines, so that the
// alphabet loader can say where an unknown letter is named.
#ifndef DACTYL_SRC_IO_RELEASE_TABLE_ENTRIES_H_
#define DACTYL_SRC_IO_RELEASE_TABLE_ENTRIES_H_

#include <string>
#include <string_view>
#include <vector>

#include "dactyl/problem.h"

namespace dactyl::internal {

struct ReleaseEntry {
  std::string from;
  std::string to;
  bool skip = false;
  int line = 0;
};

// Every well-formed entry; problems for the others. False when the file as
// a whole cannot be read.
bool ParseReleaseEntries(std::string_view xml, const std::string& path,
                         std::vector<ReleaseEntry>* entries, Problems* problems);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_IO_RELEASE_TABLE_ENTRIES_H_
