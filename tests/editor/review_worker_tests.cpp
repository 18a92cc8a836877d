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

#include "review_test_util.h"

namespace dactyl::editor {
namespace {

// Until the run is sweeping (it has counted its paths and swept some).
void WaitUntilUnderWay(const ReviewWorker& worker) {
  while (worker.work().done == 0) std::this_thread::yield();
}

using ReviewWorkerTest = testing::HandAndFixtureTest;

TEST_F(ReviewWorkerTest, TheNextStartStopsARunAndOnlyTheLatestResultArrives) {
  ReviewWorker worker(model_);
  worker.Start(testing::Generated(300), "big", 1);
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
  testing::ExpectSameAsTheSynchronousCheck(result->review, result->problems, fixture_, model_,
                                           "fx");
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
  worker.Start(testing::Generated(300), "big", 1);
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
    worker.Start(testing::Generated(300), "big", 1);
    WaitUntilUnderWay(worker);
    before = worker.work();
  }  // Joins; ThreadSanitizer and a hang would tell otherwise.
  EXPECT_LT(before.done, before.total);
}

}  // namespace
}  // namespace dactyl::editor
