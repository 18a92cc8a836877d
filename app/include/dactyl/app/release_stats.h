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
  int pairs = 0;              // Swept: ordered pairs of loaded letters.
  int skipped = 0;            // Skipped by the table.
  int suggested_skips = 0;    // Skipped by the suggestion (the direct path is free).
  int partial = 0;            // Partial in the table.
  int suggested_partial = 0;  // Partial in the suggestion.
  int disagreements = 0;      // Where the two differ in kind.
  int direct_collides = 0;    // The direct path collides.
  // The path collides even through the release, and no partial release
  // was found either.
  int stuck = 0;
  // The time from each hold to the next letter over all the pairs, as the
  // table plays them and as the suggestion would, seconds at speed 1.
  double table_seconds = 0, suggested_seconds = 0;
  int Full() const { return pairs - skipped - partial; }
  int SuggestedFull() const { return pairs - suggested_skips - suggested_partial; }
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
// "<what> in 269 of 676 pairs (39.8 %)", what = "full release", ...
std::string PairShareText(const char* what, int count, int pairs);
// The three kinds: "release skipped in ...; partial release in ...; full
// release in ...", as check and release suggest print a table.
std::string KindShareText(int skipped, int partial, int pairs);

}  // namespace dactyl::app

#endif  // DACTYL_APP_RELEASE_STATS_H_
