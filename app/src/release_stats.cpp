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
    const bool skipped = alphabet.release_table.IsSkipped(alphabet.letters[s.from].name,
                                                          alphabet.letters[s.to].name);
    ++c.pairs;
    c.skipped += skipped;
    c.suggested_skips += s.skip();
    c.disagreements += skipped != s.skip();
    c.direct_collides += s.direct_collides;
    c.stuck += s.release_collides;
  }
  return c;
}

std::string SkipShareText(int skipped, int pairs) {
  char text[96];
  std::snprintf(text, sizeof text, "release skipped in %d of %d pairs (%.1f %%)", skipped, pairs,
                pairs > 0 ? 100.0 * skipped / pairs : 0.0);
  return text;
}

}  // namespace dactyl::app
