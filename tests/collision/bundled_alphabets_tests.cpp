// SPDX-License-Identifier: MIT
// What every bundled alphabet must satisfy: it loads with no problems,
// every letter's gesture (and hold) differs from every other's, no phase
// and no path inside a gesture has parts passing through each other, and
// the release table is the collision suggestion with every played
// transition free.
#include <gtest/gtest.h>

#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/io/alphabet_io.h"
#include "test_util.h"

namespace dactyl {
namespace {

class BundledAlphabetTest : public ::testing::TestWithParam<const char*> {
 protected:
  std::string Dir() const { return testing::SourcePath(std::string("alphabets/") + GetParam()); }
};

TEST_P(BundledAlphabetTest, LoadsWithNoProblems) {
  const Result<Alphabet> a = LoadAlphabet(Dir());
  ASSERT_TRUE(a.ok()) << a.problems.ToString();
  EXPECT_TRUE(a.problems.empty()) << a.problems.ToString();
  for (const Letter& letter : a.value->letters) EXPECT_TRUE(letter.loaded) << letter.name;
}

TEST_P(BundledAlphabetTest, EveryGestureDiffersFromEveryOther) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  for (size_t i = 0; i < a.letters.size(); ++i) {
    for (size_t k = i + 1; k < a.letters.size(); ++k) {
      EXPECT_NE(a.letters[i].gesture, a.letters[k].gesture)
          << a.letters[i].name << " " << a.letters[k].name;
      EXPECT_NE(a.letters[i].gesture.Hold(), a.letters[k].gesture.Hold())
          << a.letters[i].name << " " << a.letters[k].name;
    }
  }
}

TEST_P(BundledAlphabetTest, NoPhaseHasPartsPassingThroughEachOther) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  const Problems p = CheckPhaseCollisions(a, testing::LoadBundledHand(), Dir());
  EXPECT_TRUE(p.empty()) << p.ToString();
}

// The table is the collision suggestion, and every transition it plays is
// free: skipped releases because the direct path is, played ones because
// the path through the release is.
TEST_P(BundledAlphabetTest, EveryPlayedTransitionIsFreeOfCollisions) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  const std::vector<ReleaseSuggestion> s = SuggestReleases(a, testing::LoadBundledHand());
  ASSERT_EQ(s.size(), a.letters.size() * a.letters.size());
  for (const ReleaseSuggestion& r : s) {
    const std::string pair = a.letters[r.from].name + " -> " + a.letters[r.to].name;
    const bool skipped = a.release_table.IsSkipped(a.letters[r.from].name, a.letters[r.to].name);
    EXPECT_EQ(skipped, r.skip()) << pair << ": the table differs from the suggestion";
    EXPECT_FALSE(skipped ? r.direct_collides : r.release_collides)
        << pair << " collides " << (skipped ? "directly" : "even through the release");
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, BundledAlphabetTest,
                         ::testing::Values("international", "german"));

}  // namespace
}  // namespace dactyl
