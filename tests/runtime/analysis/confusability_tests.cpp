// SPDX-License-Identifier: MIT
// Letters that look alike: on the bundled international alphabet the
// landmarks put M and N, and R and U, within 12 mm; the fists A, S and T
// within 25 mm; B and Y far apart. (The silhouettes need GL: the CLI test
// cli_check_confusable checks them.)
#include "dactyl/analysis/confusability.h"

#include <gtest/gtest.h>

#include "dactyl/io/alphabet_io.h"
#include "test_util.h"

namespace dactyl {
namespace {

class ConfusabilityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    alphabet_ = *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
    pairs_ = CompareHolds(alphabet_, testing::LoadBundledHand());
  }
  const LetterLikeness& Pair(const char* x, const char* y) const {
    int a = alphabet_.FindLetter(x), b = alphabet_.FindLetter(y);
    if (a > b) std::swap(a, b);
    for (const LetterLikeness& l : pairs_) {
      if (l.a == a && l.b == b) return l;
    }
    ADD_FAILURE() << x << " / " << y << " not compared";
    return pairs_.front();
  }
  Alphabet alphabet_;
  std::vector<LetterLikeness> pairs_;
};

TEST_F(ConfusabilityTest, EveryPairClosestFirst) {
  ASSERT_EQ(pairs_.size(), 26u * 25 / 2);
  for (size_t i = 1; i < pairs_.size(); ++i) {
    EXPECT_LE(pairs_[i - 1].distance, pairs_[i].distance);
  }
}

TEST_F(ConfusabilityTest, FlagsWhatPeopleConfuseAndNotWhatDiffers) {
  EXPECT_LE(Pair("M", "N").distance, kAlikeDistance);
  EXPECT_LE(Pair("R", "U").distance, kAlikeDistance);
  for (const auto& [x, y] : {std::pair{"A", "S"}, {"A", "T"}, {"S", "T"}}) {
    EXPECT_LE(Pair(x, y).distance, kAlikeWithOverlap) << x << " / " << y;
  }
  EXPECT_GT(Pair("B", "Y").distance, 2 * kAlikeWithOverlap);
  LetterLikeness by = Pair("B", "Y");
  by.overlap = 1;  // Even wholly overlapping silhouettes would not make them alike.
  EXPECT_FALSE(LooksAlike(by));
}

// What sets two letters apart are handshape and wrist DOFs, never the
// hand's place; the first of M / N's is the thumb's.
TEST_F(ConfusabilityTest, TheSeparatingDofsAreJoints) {
  for (const LetterLikeness& l : pairs_) {
    for (int d : l.separating) {
      ASSERT_GE(d, 0);
      EXPECT_EQ(GetDofInfo(d).unit, DofUnit::kDegrees);
    }
  }
  EXPECT_EQ(GetDofInfo(Pair("M", "N").separating[0]).group, "Thumb");
}

}  // namespace
}  // namespace dactyl
