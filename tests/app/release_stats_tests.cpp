// SPDX-License-Identifier: MIT
#include "dactyl/app/release_stats.h"

#include <gtest/gtest.h>

#include <vector>

#include "test_util.h"

namespace dactyl::app {
namespace {

ReleaseSuggestion Pair(const Alphabet& a, const char* from, const char* to, bool direct,
                       bool through_release = false) {
  ReleaseSuggestion s;
  s.from = a.FindLetter(from);
  s.to = a.FindLetter(to);
  s.direct_collides = direct;
  s.release_collides = through_release;
  return s;
}

// The fixture's table skips A -> B, B -> A and B -> E.
TEST(ReleaseStatsTest, CountsTheTableAgainstTheSuggestion) {
  const Alphabet a = testing::LoadFixture();
  const std::vector<ReleaseSuggestion> s = {
      Pair(a, "A", "B", false),       // Skipped, suggested skip: agree.
      Pair(a, "B", "A", true),        // Skipped, but collides: disagree.
      Pair(a, "B", "E", true, true),  // Skipped, collides, even through the release: disagree.
      Pair(a, "A", "C", false),       // Released, but free: disagree.
      Pair(a, "C", "A", true),        // Released and collides: agree.
  };
  const ReleaseStats c = CountReleaseStats(a, s);
  EXPECT_EQ(c.pairs, 5);
  EXPECT_EQ(c.skipped, 3);
  EXPECT_EQ(c.suggested_skips, 2);
  EXPECT_EQ(c.disagreements, 3);
  EXPECT_EQ(c.direct_collides, 3);
  EXPECT_EQ(c.stuck, 1);
  EXPECT_DOUBLE_EQ(c.SkippedPercent(), 60);
  EXPECT_DOUBLE_EQ(c.SuggestedPercent(), 40);
}

// A review made before letters were deleted names indices the alphabet no
// longer has: they are left out, not read past the end.
TEST(ReleaseStatsTest, SuggestionsForLettersNoLongerThereAreLeftOut) {
  const Alphabet a = testing::LoadFixture();
  ReleaseSuggestion stale;
  stale.from = static_cast<int>(a.letters.size());
  stale.to = 0;
  const ReleaseStats c = CountReleaseStats(a, {stale, Pair(a, "A", "B", false)});
  EXPECT_EQ(c.pairs, 1);
  EXPECT_EQ(c.skipped, 1);
  EXPECT_EQ(CountReleaseStats(a, {}).SkippedPercent(), 0);
}

TEST(ReleaseStatsTest, TheShareReadsTheSameEverywhere) {
  EXPECT_EQ(SkipShareText(269, 676), "release skipped in 269 of 676 pairs (39.8 %)");
  EXPECT_EQ(SkipShareText(0, 0), "release skipped in 0 of 0 pairs (0.0 %)");
}

}  // namespace
}  // namespace dactyl::app
