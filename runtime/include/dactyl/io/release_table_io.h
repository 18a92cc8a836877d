// SPDX-License-Identifier: MIT
// Reading and writing the release table file (release.xml):
//
//   <release-table>
//     <skip from="A" to="B"/>      the release of A is skipped before B
//     <release from="B" to="C"/>   (optional) the release is played
//   </release-table>
//
// Unlisted pairs play the release. alphabets/release-table.dtd is the DTD.
#ifndef DACTYL_IO_RELEASE_TABLE_IO_H_
#define DACTYL_IO_RELEASE_TABLE_IO_H_

#include <string>
#include <string_view>

#include "dactyl/motion/release_table.h"
#include "dactyl/problem.h"

namespace dactyl {

Result<ReleaseTable> ParseReleaseTable(std::string_view xml, const std::string& path);
Result<ReleaseTable> LoadReleaseTable(const std::string& path);
// Lists the skipped pairs, sorted.
std::string FormatReleaseTable(const ReleaseTable& table);
Problems SaveReleaseTable(const std::string& path, const ReleaseTable& table,
                          bool* written = nullptr);

}  // namespace dactyl

#endif  // DACTYL_IO_RELEASE_TABLE_IO_H_
