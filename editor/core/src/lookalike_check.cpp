// SPDX-License-Identifier: MIT
#include "dactyl/editor/lookalike_check.h"

#include "dactyl/app/silhouettes.h"

namespace dactyl::editor {

bool LookalikeCheck::Start(const Alphabet& alphabet) {
  return job_.Start([this, alphabet] {
    LookalikeResult r;
    std::vector<LetterLikeness> pairs = CompareHolds(alphabet, model_);
    r.problems =
        app::MeasureSilhouetteOverlap(alphabet, model_, meshes_, kLookalikeSilhouetteSize, &pairs);
    for (const LetterLikeness& l : pairs) {
      const bool alike = LooksAlike(l);
      r.flagged += alike;
      r.pairs.push_back({alphabet.letters[l.a].name, alphabet.letters[l.b].name, l, alike});
    }
    return r;
  });
}

}  // namespace dactyl::editor
