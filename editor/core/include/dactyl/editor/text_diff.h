// SPDX-License-Identifier: MIT
// The difference between two versions of a text file, line by line, for
// showing an author what another program changed. No ImGui.
#ifndef DACTYL_EDITOR_TEXT_DIFF_H_
#define DACTYL_EDITOR_TEXT_DIFF_H_

#include <string>

namespace dactyl::editor {

// The lines only `ours` has ("- line") and those only `theirs` has
// ("+ line"), in order, with "@@ line N" before each run of changes (N: its
// line in `ours`). Common lines are left out. Texts of more than
// `max_lines` lines are not compared line by line: the result says so.
std::string LineDiff(const std::string& ours, const std::string& theirs, int max_lines = 5000);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_TEXT_DIFF_H_
