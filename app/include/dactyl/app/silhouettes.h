// SPDX-License-Identifier: MIT
// The holds' silhouettes from the viewer's view, rendered headless (EGL),
// and how much each pair of letters overlaps: the second measure of how
// alike two letters look (dactyl/analysis/confusability.h the first).
#ifndef DACTYL_APP_SILHOUETTES_H_
#define DACTYL_APP_SILHOUETTES_H_

#include <vector>

#include "dactyl/analysis/confusability.h"
#include "dactyl/app/load_report.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::app {

// Sets `overlap` (intersection over union of the hand's pixels, `size`
// pixels square, one camera for all) on every entry of `pairs`; problems
// when no GL context could be made (the overlaps stay -1).
Problems MeasureSilhouetteOverlap(const Alphabet& alphabet, const HandModel& model,
                                  const HandMeshes& meshes, int size,
                                  std::vector<LetterLikeness>* pairs);

}  // namespace dactyl::app

#endif  // DACTYL_APP_SILHOUETTES_H_
