// SPDX-License-Identifier: MIT
// The alphabet-wide collision checks with a progress hook: the same
// results as without one, a count that climbs to its total, and a stop
// that takes effect at the next call.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dactyl/collision/alphabet_collisions.h"
#include "suggestion_text.h"
#include "test_util.h"

namespace dactyl {
namespace {

std::vector<std::string> Texts(const std::vector<ReleaseSuggestion>& suggestions) {
  std::vector<std::string> out;
  for (const ReleaseSuggestion& s : suggestions) out.push_back(testing::SuggestionText(s));
  return out;
}

// What a hook heard: every (done, total) in order.
struct Calls {
  std::vector<std::pair<int64_t, int64_t>> heard;
  int64_t stop_at = -1;  // Ask to stop once done reaches this (-1: never).
  ProgressHook Hook() {
    return [this](int64_t done, int64_t total) {
      heard.emplace_back(done, total);
      return stop_at < 0 || done < stop_at;
    };
  }
};

using CollisionProgressTest = testing::HandAndFixtureTest;

TEST_F(CollisionProgressTest, SuggestionsWithAHookAreTheSameAndCountEveryPath) {
  Calls calls;
  const std::vector<ReleaseSuggestion> with =
      SuggestReleases(fixture_, model_, kDefaultCollisionTolerance, calls.Hook());
  EXPECT_EQ(Texts(with), Texts(SuggestReleases(fixture_, model_)));
  // 10 letters: 100 direct paths, 100 out of a release, 10 into one.
  ASSERT_GE(calls.heard.size(), 2u);
  EXPECT_EQ(calls.heard.front(), std::make_pair(int64_t{0}, int64_t{210}));
  EXPECT_EQ(calls.heard.back(), std::make_pair(int64_t{210}, int64_t{210}));
  for (size_t i = 1; i < calls.heard.size(); ++i) {
    EXPECT_GE(calls.heard[i].first, calls.heard[i - 1].first);
    EXPECT_EQ(calls.heard[i].second, 210);
  }
}

TEST_F(CollisionProgressTest, AHookThatSaysStopEndsTheSweepAtItsNextCall) {
  const Alphabet international =
      *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
  Calls calls;
  calls.stop_at = 100;  // Of 26 * 26 * 2 + 26 = 1,378 paths.
  EXPECT_TRUE(
      SuggestReleases(international, model_, kDefaultCollisionTolerance, calls.Hook()).empty());
  ASSERT_FALSE(calls.heard.empty());
  // The call that said stop was the last one, a few dozen paths past 100.
  EXPECT_GE(calls.heard.back().first, 100);
  EXPECT_LT(calls.heard.back().first, 200);
  EXPECT_EQ(calls.heard.back().second, 1378);
  for (size_t i = 0; i + 1 < calls.heard.size(); ++i) EXPECT_LT(calls.heard[i].first, 100);
}

TEST_F(CollisionProgressTest, ThePhaseCheckCountsLettersAndStopsBetweenThem) {
  Calls calls;
  const Problems with =
      CheckPhaseCollisions(fixture_, model_, "fx", kDefaultCollisionTolerance, calls.Hook());
  EXPECT_EQ(with.ToString(), CheckPhaseCollisions(fixture_, model_, "fx").ToString());
  ASSERT_EQ(calls.heard.size(), 11u);  // Before each of 10 letters, and at the end.
  for (int64_t i = 0; i <= 10; ++i) {
    EXPECT_EQ(calls.heard[i], std::make_pair(i, int64_t{10}));
  }
  // Stopped before the fourth letter: only the first three letters' warnings.
  Calls stopping;
  stopping.stop_at = 3;
  const Problems part =
      CheckPhaseCollisions(fixture_, model_, "fx", kDefaultCollisionTolerance, stopping.Hook());
  EXPECT_EQ(stopping.heard.size(), 4u);
  EXPECT_FALSE(part.empty());           // A's six,
  EXPECT_LT(part.size(), with.size());  // of the fixture's 36.
  Alphabet first_three = fixture_;
  first_three.letters.resize(3);
  EXPECT_EQ(part.ToString(), CheckPhaseCollisions(first_three, model_, "fx").ToString());
}

}  // namespace
}  // namespace dactyl
