// SPDX-License-Identifier: MIT
#include "dactyl/app/release_stats.h"

#include <cstdio>

namespace dactyl::app {

ReleaseStats CountReleaseStats(const Alphabet& alphabet,
                               const std::vector<ReleaseSuggestion>& suggestions) {
  ReleaseStats c;
  const int n = static_cast<int>(alphabet.letters.size());
  for (const ReleaseSuggestion& s : suggestions) {
    if (s.from < 0 || s.to < 0 || s.from >= n || s.to >= n) continue;
    const std::string& from = alphabet.letters[s.from].name;
    const std::string& to = alphabet.letters[s.to].name;
    const TransitionKind table = alphabet.release_table.Kind(from, to);
    ++c.pairs;
    c.skipped += table == TransitionKind::kDirect;
    c.partial += table == TransitionKind::kPartial;
    c.suggested_skips += s.skip();
    c.suggested_partial += s.kind() == TransitionKind::kPartial;
    c.disagreements += table != s.kind();
    c.direct_collides += s.direct_collides;
    c.stuck += s.release_collides && !s.partial_found;
    c.suggested_seconds += s.seconds();
    if (table == TransitionKind::kDirect) {
      c.table_seconds += s.direct_seconds;
    } else if (table == TransitionKind::kRelease) {
      c.table_seconds += s.release_seconds;
    } else {
      const Gesture& a = alphabet.letters[s.from].gesture;
      const Phase& next = alphabet.letters[s.to].gesture.phases.front();
      const Phase via =
          ViaPose(a.Hold(), a.Release(), next, *alphabet.release_table.Partial(from, to));
      c.table_seconds += ViaLegDurations(a.Hold(), via, next, SecondsPerUnit(alphabet.timing),
                                         alphabet.timing.min_transition)
                             .Total();
    }
  }
  return c;
}

std::string PairShareText(const char* what, int count, int pairs) {
  char text[128];
  std::snprintf(text, sizeof text, "%s in %d of %d pairs (%.1f %%)", what, count, pairs,
                pairs > 0 ? 100.0 * count / pairs : 0.0);
  return text;
}

std::string SkipShareText(int skipped, int pairs) {
  return PairShareText("release skipped", skipped, pairs);
}

std::string KindShareText(int skipped, int partial, int pairs) {
  return SkipShareText(skipped, pairs) + "; " + PairShareText("partial release", partial, pairs) +
         "; " + PairShareText("full release", pairs - skipped - partial, pairs);
}

}  // namespace dactyl::app
