// SPDX-License-Identifier: MIT
// SuggestReleases with the ends of every path it sweeps recorded, for the
// benchmark that checks the same paths through FCL. Private to
// dactyl_collision.
#ifndef DACTYL_COLLISION_SRC_SUGGEST_RELEASES_H_
#define DACTYL_COLLISION_SRC_SUGGEST_RELEASES_H_

#include <utility>
#include <vector>

#include "dactyl/collision/alphabet_collisions.h"

namespace dactyl::internal {

std::vector<ReleaseSuggestion> SuggestReleasesTraced(const Alphabet& alphabet,
                                                     const HandModel& model, float tolerance,
                                                     const ProgressHook& progress,
                                                     bool search_partial,
                                                     std::vector<std::pair<Phase, Phase>>* paths);

}  // namespace dactyl::internal

#endif  // DACTYL_COLLISION_SRC_SUGGEST_RELEASES_H_
