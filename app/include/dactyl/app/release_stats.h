// SPDX-License-Identifier: MIT
// The release table against the collision suggestion, counted one way for
// `dactyl check`, `dactyl release suggest` and the editor's release grid.
// Only pairs of loaded letters count (CountSkippedReleases: the pairs that
// can be spelled and swept).
#ifndef DACTYL_APP_RELEASE_STATS_H_
#define DACTYL_APP_RELEASE_STATS_H_

#include <string>
#include <vector>

#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/motion/alphabet.h"

namespace dactyl::app {

struct ReleaseStats {
  int pairs = 0;            // Swept: ordered pairs of loaded letters.
  int skipped = 0;          // Skipped by the table.
  int suggested_skips = 0;  // Skipped by the suggestion (the direct path is free).
  int disagreements = 0;    // Where the two differ.
  int direct_collides = 0;  // The direct path collides.
  int stuck = 0;            // The path collides even through the release.
  double SkippedPercent() const { return Percent(skipped); }
  double SuggestedPercent() const { return Percent(suggested_skips); }
  double Percent(int k) const { return pairs > 0 ? 100.0 * k / pairs : 0.0; }
};

// Over `suggestions` (SuggestReleases': indices into alphabet.letters; one
// whose letters the alphabet no longer has is left out), against the
// alphabet's table.
ReleaseStats CountReleaseStats(const Alphabet& alphabet,
                               const std::vector<ReleaseSuggestion>& suggestions);

// "release skipped in 269 of 676 pairs (39.8 %)".
std::string SkipShareText(int skipped, int pairs);

}  // namespace dactyl::app

#endif  // DACTYL_APP_RELEASE_STATS_H_
