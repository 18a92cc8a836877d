// SPDX-License-Identifier: MIT
// Shared by the tests of the editor's collision check: a large alphabet,
// and the check as the editor once ran it, on the calling thread.
#ifndef DACTYL_TESTS_EDITOR_REVIEW_TEST_UTIL_H_
#define DACTYL_TESTS_EDITOR_REVIEW_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <string>

#include "../collision/suggestion_text.h"
#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/editor/release_review.h"
#include "test_util.h"

namespace dactyl::testing {

// `count` letters cycling through the international alphabet's, named
// A0, B0, ... Z0, A1, ... (scripts/generated_alphabet.sh writes the same
// letters to disk, each copy's first phase moved a little).
inline Alphabet Generated(int count) {
  const Alphabet international = *LoadAlphabet(SourcePath("alphabets/international")).value;
  Alphabet a = international;
  a.letters.clear();
  const int n = static_cast<int>(international.letters.size());
  for (int i = 0; i < count; ++i) {
    Letter letter = international.letters[i % n];
    letter.name += std::to_string(i / n);
    letter.file = letter.name + ".xml";
    a.letters.push_back(letter);
  }
  return a;
}

// `review` and `problems` are what the editor's old synchronous check
// (ReleaseReview::Update, CheckPhaseCollisions, StuckTransitions) gives
// for `alphabet`, to the last bit.
inline void ExpectSameAsTheSynchronousCheck(const editor::ReleaseReview& review,
                                            const Problems& problems, const Alphabet& alphabet,
                                            const HandModel& model, const std::string& dir) {
  editor::ReleaseReview expected(model);
  ASSERT_TRUE(expected.Update(alphabet));
  ASSERT_EQ(review.size(), expected.size());
  for (int a = 0; a < expected.size(); ++a) {
    for (int b = 0; b < expected.size(); ++b) {
      const ReleaseSuggestion* got = review.At(a, b);
      const ReleaseSuggestion* want = expected.At(a, b);
      ASSERT_EQ(got == nullptr, want == nullptr) << a << " -> " << b;
      if (want != nullptr) EXPECT_EQ(SuggestionText(*got), SuggestionText(*want));
    }
  }
  Problems expected_problems = CheckPhaseCollisions(alphabet, model, dir);
  expected_problems.Append(expected.StuckTransitions(alphabet, dir));
  EXPECT_EQ(problems.ToString(), expected_problems.ToString());
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_EDITOR_REVIEW_TEST_UTIL_H_
