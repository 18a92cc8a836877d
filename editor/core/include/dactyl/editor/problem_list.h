// SPDX-License-Identifier: MIT
// The problems the editor lists for its document: those of the files as
// they were loaded (or saved), with the checks of the whole alphabet (no
// letters, identical gestures; ValidateAlphabet) made again on the
// document as it is, so that they come and go with the edits. No ImGui.
#ifndef DACTYL_EDITOR_PROBLEM_LIST_H_
#define DACTYL_EDITOR_PROBLEM_LIST_H_

#include <string>

#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

// `file_problems` without the whole-alphabet checks of `loaded`, the
// alphabet they were found in: what stays true of the files whatever the
// document becomes.
Problems WithoutWholeAlphabetChecks(const Problems& file_problems, const Alphabet& loaded,
                                    const std::string& dir);

// Those problems, then the whole-alphabet checks of `current`.
Problems CurrentProblems(const Problems& file_problems, const Alphabet& current,
                         const std::string& dir);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_PROBLEM_LIST_H_
