// SPDX-License-Identifier: MIT
#include "dactyl/editor/problem_list.h"

#include <set>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/reference_images_io.h"

namespace dactyl::editor {

Problems WithoutWholeAlphabetChecks(const Problems& file_problems, const Alphabet& loaded,
                                    const std::string& dir) {
  std::set<std::string> stale;
  for (const Problem& p : ValidateAlphabet(loaded, dir)) stale.insert(p.ToString());
  Problems problems;
  for (const Problem& p : file_problems) {
    if (!stale.count(p.ToString())) problems.Add(p);
  }
  return problems;
}

Problems CurrentProblems(const Problems& file_problems, const Alphabet& current,
                         const std::string& dir) {
  Problems problems = file_problems;
  problems.Append(ValidateAlphabet(current, dir));
  return problems;
}

Problems ReferenceImageProblems(const Document& doc) {
  Problems problems;
  for (const LetterReference& r : doc.References()) {
    const std::string why = ReferenceImageFileProblem(doc.dir(), r.reference.image);
    if (!why.empty()) {
      problems.AddError(JoinPath(doc.dir(), kReferencesFileName), 0,
                        "letter '" + r.letter + "': " + why);
    }
  }
  return problems;
}

}  // namespace dactyl::editor
