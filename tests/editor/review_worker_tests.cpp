// SPDX-License-Identifier: MIT
// The collision check on its own thread: only the latest run's result is
// delivered, and it is what the check on the calling thread gives; the
// progress reaches 1; a cancel stops a large run within a few dozen paths;
// the worker can be destroyed mid-run. No timing: the waits below wait for
// a state, never for a clock. Run under ThreadSanitizer too (see
// docs/robustness.md).
#include "dactyl/editor/review_worker.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "../runtime/test_util.h"
#include "dactyl/alphabet_collisions.h"

namespace dactyl::editor {
namespace {

// `count` letters cycling through the international alphabet's, named
// A0, B0, ... Z0, A1, ... (the editor's 1,000-letter benchmark is made the
// same way).
Alphabet Generated(int count) {
  const Alphabet international =
      *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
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

// Until the run is sweeping (it has counted its paths and swept some).
void WaitUntilUnderWay(const ReviewWorker& worker) {
  while (worker.work().done == 0) std::this_thread::yield();
}

// The review and problems the editor's old synchronous check gave.
void ExpectSameAsTheSynchronousCheck(const ReviewResult& result, const Alphabet& alphabet,
                                     const HandModel& model, const std::string& dir) {
  ReleaseReview expected(model);
  ASSERT_TRUE(expected.Update(alphabet));
  ASSERT_EQ(result.review.size(), expected.size());
  for (int a = 0; a < expected.size(); ++a) {
    for (int b = 0; b < expected.size(); ++b) {
      const ReleaseSuggestion* got = result.review.At(a, b);
      const ReleaseSuggestion* want = expected.At(a, b);
      ASSERT_EQ(got == nullptr, want == nullptr) << a << " -> " << b;
      if (want != nullptr) {
        EXPECT_EQ(testing::SuggestionText(*got), testing::SuggestionText(*want));
      }
    }
  }
  Problems problems = CheckPhaseCollisions(alphabet, model, dir);
  problems.Append(expected.StuckTransitions(alphabet, dir));
  EXPECT_EQ(result.problems.ToString(), problems.ToString());
}

using ReviewWorkerTest = testing::HandAndFixtureTest;

TEST_F(ReviewWorkerTest, TheNextStartStopsARunAndOnlyTheLatestResultArrives) {
  ReviewWorker worker(model_);
  worker.Start(Generated(300), "big", 1);
  WaitUntilUnderWay(worker);
  EXPECT_TRUE(worker.busy());
  EXPECT_FALSE(worker.Poll());  // 180,300 paths: far from done.
  worker.Start(fixture_, "fx", 2);
  worker.Wait();
  std::optional<ReviewResult> result = worker.Poll();
  ASSERT_TRUE(result);
  EXPECT_EQ(result->generation, 2);
  EXPECT_FALSE(worker.busy());
  EXPECT_FALSE(worker.Poll());  // Delivered once; the first run never.
  ExpectSameAsTheSynchronousCheck(*result, fixture_, model_, "fx");
  EXPECT_EQ(result->review.Count(fixture_).stuck, 74);
}

TEST_F(ReviewWorkerTest, AResultNotYetTakenIsDroppedByTheNextStart) {
  ReviewWorker worker(model_);
  worker.Start(fixture_, "fx", 1);
  worker.Wait();
  Alphabet edited = fixture_;
  edited.letters.resize(4);
  worker.Start(edited, "fx", 2);
  worker.Wait();
  std::optional<ReviewResult> result = worker.Poll();
  ASSERT_TRUE(result);
  EXPECT_EQ(result->generation, 2);
  EXPECT_EQ(result->review.size(), 4);
  EXPECT_FALSE(worker.Poll());
}

TEST_F(ReviewWorkerTest, ProgressClimbsToOneAndCountsEveryPathAndLetter) {
  ReviewWorker worker(model_);
  EXPECT_EQ(worker.progress(), 0.f);
  worker.Start(fixture_, "fx", 7);
  float last = 0;
  while (!worker.Poll()) {  // Until delivered; never backwards on the way.
    const float p = worker.progress();
    EXPECT_GE(p, last);
    EXPECT_LE(p, 1.f);
    last = p;
    std::this_thread::yield();
  }
  EXPECT_EQ(worker.progress(), 1.f);
  // 10 letters: 210 paths (100 direct, 100 out of a release, 10 into one),
  // then the 10 letters' own phases.
  EXPECT_EQ(worker.work().done, 220);
  EXPECT_EQ(worker.work().total, 220);
}

TEST_F(ReviewWorkerTest, CancelStopsALargeRunWithinAFewDozenPaths) {
  ReviewWorker worker(model_);
  worker.Start(Generated(300), "big", 1);
  WaitUntilUnderWay(worker);
  const ReviewWorker::Work asked = worker.Cancel();
  const ReviewWorker::Work stopped = worker.work();
  EXPECT_EQ(asked.total, 300 * 300 * 2 + 300 + 300);
  // The sweep asks every 16 paths whether to go on.
  EXPECT_GE(stopped.done, asked.done);
  EXPECT_LE(stopped.done - asked.done, 16);
  EXPECT_LT(stopped.done, stopped.total / 2);
  EXPECT_FALSE(worker.busy());
  EXPECT_FALSE(worker.Poll());
  EXPECT_LT(worker.progress(), 1.f);
  // And the worker runs again after a cancel.
  worker.Start(fixture_, "fx", 2);
  worker.Wait();
  ASSERT_TRUE(worker.Poll());
}

TEST_F(ReviewWorkerTest, DestroyingTheWorkerMidRunJoinsItsThread) {
  ReviewWorker::Work before;
  {
    ReviewWorker worker(model_);
    worker.Start(Generated(300), "big", 1);
    WaitUntilUnderWay(worker);
    before = worker.work();
  }  // Joins; ThreadSanitizer and a hang would tell otherwise.
  EXPECT_LT(before.done, before.total);
}

TEST_F(ReviewWorkerTest, OnlyTheLettersDecideWhetherTheCheckMustRunAgain) {
  Alphabet other = fixture_;
  other.release_table.SetSkipped("A", "B", !other.release_table.IsSkipped("A", "B"));
  other.name = "renamed alphabet";
  EXPECT_TRUE(SameCollisionInput(fixture_, other));
  other.letters[2].gesture.phases[0][Dof::kWristX] += 1;
  EXPECT_FALSE(SameCollisionInput(fixture_, other));
  other = fixture_;
  other.letters[0].name = "Q";
  EXPECT_FALSE(SameCollisionInput(fixture_, other));
  other = fixture_;
  other.letters.pop_back();
  EXPECT_FALSE(SameCollisionInput(fixture_, other));
}

}  // namespace
}  // namespace dactyl::editor
