// SPDX-License-Identifier: MIT
// The problems the editor lists for its document: those of the files as
// they were loaded (or saved), with the checks of the whole alphabet (no
// letters, identical gestures; ValidateAlphabet) made again on the
// document as it is, so that they come and go with the edits; and so are
// those of the reference images' files. No ImGui.
#ifndef DACTYL_EDITOR_PROBLEM_LIST_H_
#define DACTYL_EDITOR_PROBLEM_LIST_H_

#include <string>

#include "dactyl/editor/document.h"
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

// The reference images of `doc`'s letters that are missing or no PNG or
// JPEG, as errors of references.json ("letter 'A': image 'a.png' not
// found").
Problems ReferenceImageProblems(const Document& doc);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_PROBLEM_LIST_H_
