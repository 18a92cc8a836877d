// SPDX-License-Identifier: MIT
// The bundled international alphabet: loads cleanly, every letter differs,
// no hold phase has parts passing through each other, J and Z move.
#include <gtest/gtest.h>

#include <cmath>

#include "dactyl/alphabet_collisions.h"
#include "dactyl/alphabet_io.h"
#include "dactyl/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

const std::string kDir = testing::SourcePath("alphabets/international");

TEST(InternationalAlphabetTest, LoadsWithNoProblems) {
  const Result<Alphabet> a = LoadAlphabet(kDir);
  ASSERT_TRUE(a.ok()) << a.problems.ToString();
  EXPECT_TRUE(a.problems.empty()) << a.problems.ToString();
  ASSERT_EQ(a.value->letters.size(), 26u);
  for (char c = 'A'; c <= 'Z'; ++c) {
    const int i = a.value->FindLetter(std::string(1, c));
    ASSERT_GE(i, 0) << c;
    EXPECT_EQ(a.value->letters[i].file, std::string(1, c) + ".xml");
    EXPECT_TRUE(a.value->letters[i].loaded);
  }
}

TEST(InternationalAlphabetTest, EveryGestureDiffersFromEveryOther) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  for (size_t i = 0; i < a.letters.size(); ++i) {
    for (size_t k = i + 1; k < a.letters.size(); ++k) {
      EXPECT_NE(a.letters[i].gesture, a.letters[k].gesture)
          << a.letters[i].name << " " << a.letters[k].name;
      EXPECT_NE(a.letters[i].gesture.Hold(), a.letters[k].gesture.Hold())
          << a.letters[i].name << " " << a.letters[k].name;
    }
  }
}

TEST(InternationalAlphabetTest, NoPhaseHasPartsPassingThroughEachOther) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  const Problems p = CheckPhaseCollisions(a, testing::LoadBundledHand(), kDir);
  EXPECT_TRUE(p.empty()) << p.ToString();
}

// The table is the collision suggestion, and every transition it plays is
// free: skipped releases because the direct path is, played ones because
// the path through the release is.
TEST(InternationalAlphabetTest, EveryPlayedTransitionIsFreeOfCollisions) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  const std::vector<ReleaseSuggestion> s = SuggestReleases(a, testing::LoadBundledHand());
  ASSERT_EQ(s.size(), 676u);
  for (const ReleaseSuggestion& r : s) {
    const std::string pair = a.letters[r.from].name + " -> " + a.letters[r.to].name;
    const bool skipped = a.release_table.IsSkipped(a.letters[r.from].name, a.letters[r.to].name);
    EXPECT_EQ(skipped, r.skip()) << pair << ": the table differs from the suggestion";
    EXPECT_FALSE(skipped ? r.direct_collides : r.release_collides)
        << pair << " collides " << (skipped ? "directly" : "even through the release");
  }
}

TEST(InternationalAlphabetTest, JAndZTraceAPath) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  for (const char* name : {"J", "Z"}) {
    const Gesture& g = a.letters[a.FindLetter(name)].gesture;
    ASSERT_GE(g.HoldIndex(), 2) << name;
    float travel = 0;
    for (int p = 1; p <= g.HoldIndex(); ++p) {
      travel += std::fabs(g.phases[p][Dof::kHandTx] - g.phases[p - 1][Dof::kHandTx]) +
                std::fabs(g.phases[p][Dof::kHandTy] - g.phases[p - 1][Dof::kHandTy]);
    }
    EXPECT_GT(travel, 6.f) << name;  // Centimetres of path.
  }
  // Static letters do not move the hand on their way in.
  const Gesture& b = a.letters[a.FindLetter("B")].gesture;
  for (const Phase& p : b.phases) EXPECT_EQ(p[Dof::kHandTx], b.Hold()[Dof::kHandTx]);
}

TEST(InternationalAlphabetTest, ThumbSeparatesTheClosedHandLetters) {
  // A, S, T, M, N, E differ in the thumb (reference 1b).
  const Alphabet a = *LoadAlphabet(kDir).value;
  const char* group[] = {"A", "S", "T", "M", "N", "E"};
  for (const char* x : group) {
    for (const char* y : group) {
      if (std::string(x) >= y) continue;
      const Phase& px = a.letters[a.FindLetter(x)].gesture.Hold();
      const Phase& py = a.letters[a.FindLetter(y)].gesture.Hold();
      float thumb = 0;
      for (Dof d : {Dof::kThumb1x, Dof::kThumb1y, Dof::kThumb1z, Dof::kThumb2x}) {
        thumb += std::fabs(px[d] - py[d]);
      }
      EXPECT_GT(thumb, 10.f) << x << " vs " << y;
    }
  }
}

TEST(InternationalAlphabetTest, ReleaseTableSkipsAShareOfThePairs) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  const int skipped = a.release_table.SkipCount();
  EXPECT_GT(skipped, 676 / 5);
  EXPECT_LT(skipped, 676 * 3 / 4);
}

}  // namespace
}  // namespace dactyl
