// SPDX-License-Identifier: MIT
// Which letters of an alphabet look alike from where the reader sits: the
// holds' joints and fingertips (the 21 landmarks of hand_landmarks.h)
// projected into the viewer's view (along -z: x and y), compared point by
// point, and for each pair the DOFs whose change would set them apart
// fastest. The rendered silhouettes' overlap, which needs GL, is added by
// the programs (app/silhouettes.h).
#ifndef DACTYL_ANALYSIS_CONFUSABILITY_H_
#define DACTYL_ANALYSIS_CONFUSABILITY_H_

#include <array>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/motion/alphabet.h"

namespace dactyl {

struct LetterLikeness {
  int a = -1, b = -1;  // Indices into Alphabet::letters, a < b.
  // Root mean square of the 21 projected landmarks' distances, metres.
  float distance = 0;
  // The DOFs of a's hold that, moved, would set the two apart fastest
  // (the landmark distance's gradient), most first; their signs say which
  // way (+1 up, -1 down).
  std::array<int, 3> separating{{-1, -1, -1}};
  std::array<int, 3> direction{{0, 0, 0}};
  // The silhouettes' intersection over union, 0..1; -1 until measured.
  float overlap = -1;
};

// Two holds look alike when their landmarks are within kAlikeDistance
// (whatever the silhouettes), or within kAlikeWithOverlap and their
// silhouettes overlap by at least kAlikeOverlap. Set on the bundled
// alphabets: M / N, R / U and the fists A, S, T (and M, N, E) from the
// viewer's side are flagged, B / Y is far from it (docs/authoring.md).
inline constexpr float kAlikeDistance = 0.012f;     // 12 mm.
inline constexpr float kAlikeWithOverlap = 0.025f;  // 25 mm.
inline constexpr float kAlikeOverlap = 0.8f;
bool LooksAlike(const LetterLikeness& l);

// Every pair of loaded letters, closest first.
std::vector<LetterLikeness> CompareHolds(const Alphabet& alphabet, const HandModel& model);

}  // namespace dactyl

#endif  // DACTYL_ANALYSIS_CONFUSABILITY_H_
