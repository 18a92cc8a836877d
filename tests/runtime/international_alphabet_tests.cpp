// SPDX-License-Identifier: MIT
// The bundled international alphabet: its 26 letters and files, J and Z
// move, the thumb tells the closed-hand letters apart. What every bundled
// alphabet must satisfy is in bundled_alphabets_tests.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

const std::string kDir = testing::SourcePath("alphabets/international");

TEST(InternationalAlphabetTest, HasTheLettersAToZInTheirFiles) {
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
