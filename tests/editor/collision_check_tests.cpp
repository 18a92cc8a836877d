// SPDX-License-Identifier: MIT
// What the panels read of the collision check: the last finished review,
// kept until a newer one has finished for the letters as they are; a new
// run only after an edit of a letter; a run of letters edited since never
// shown. No window, no timing.
#include "dactyl/editor/collision_check.h"

#include <gtest/gtest.h>

#include <optional>

#include "review_test_util.h"

namespace dactyl::editor {
namespace {

// Each test starts with the fixture just opened (its run started) and a
// copy of it to edit.
class CollisionCheckTest : public testing::HandAndFixtureTest {
 protected:
  void SetUp() override {
    HandAndFixtureTest::SetUp();
    check_.emplace(model_);
    check_->Open(fixture_, "fx");
    edited_ = fixture_;
  }
  // Until the run's result has been taken or dropped: true when taken.
  bool PollUntilDone() {
    bool took = false;
    while (check_->running()) took |= check_->Poll();
    return took;
  }
  void ExpectTheCheckOf(const Alphabet& alphabet) {
    testing::ExpectSameAsTheSynchronousCheck(check_->review(), check_->problems(), alphabet, model_,
                                             "fx");
  }
  std::optional<CollisionCheck> check_;
  Alphabet edited_;
};

TEST_F(CollisionCheckTest, OpeningChecksAtOnceOnTheWorker) {
  EXPECT_TRUE(check_->checking());
  EXPECT_FALSE(check_->due());
  EXPECT_EQ(check_->review().size(), 0);  // Nothing shown until it has finished.
  EXPECT_TRUE(PollUntilDone());
  EXPECT_FALSE(check_->checking());
  ExpectTheCheckOf(fixture_);
}

TEST_F(CollisionCheckTest, AnEditOfTheReleaseTableAloneNeedsNoNewCheck) {
  check_->Finish(fixture_);
  edited_.release_table.SetSkipped("A", "B", !edited_.release_table.IsSkipped("A", "B"));
  check_->Edited(edited_);
  EXPECT_FALSE(check_->due());
  EXPECT_FALSE(check_->checking());
}

TEST_F(CollisionCheckTest, TheLastReviewStaysUntilTheCheckOfTheEditHasFinished) {
  check_->Finish(fixture_);
  ASSERT_EQ(check_->review().size(), 10);
  edited_.letters.pop_back();
  check_->Edited(edited_);
  EXPECT_TRUE(check_->due());
  EXPECT_TRUE(check_->checking());
  EXPECT_EQ(check_->progress(), 0.f);
  check_->Start(edited_);
  EXPECT_EQ(check_->review().size(), 10);  // Still the last finished one.
  EXPECT_TRUE(PollUntilDone());
  ExpectTheCheckOf(edited_);
}

TEST_F(CollisionCheckTest, ARunOfLettersEditedSinceItStartedIsNeverShown) {
  edited_.letters[1].gesture.phases[0][Dof::kWristX] += 5;
  check_->Edited(edited_);  // Before the run of the fixture has been taken.
  EXPECT_FALSE(PollUntilDone());
  EXPECT_EQ(check_->review().size(), 0);
  EXPECT_TRUE(check_->due());
  check_->Finish(edited_);  // Starts the due check.
  EXPECT_FALSE(check_->checking());
  ExpectTheCheckOf(edited_);
}

TEST_F(CollisionCheckTest, AnEditUndoneBeforeTheRunFinishedKeepsTheRun) {
  edited_.letters[1].name = "BB";
  check_->Edited(edited_);
  check_->Edited(fixture_);  // Undo: the letters the run is checking.
  EXPECT_FALSE(check_->due());
  EXPECT_TRUE(PollUntilDone());
  EXPECT_EQ(check_->review().size(), 10);
}

TEST_F(CollisionCheckTest, OpeningAnotherAlphabetDropsTheOldCheck) {
  check_->Open(testing::Generated(300), "big");
  check_->Open(fixture_, "fx");  // Stops the 300-letter run and waits for it.
  check_->Finish(fixture_);
  ExpectTheCheckOf(fixture_);
}

TEST_F(CollisionCheckTest, OnlyTheLettersDecideWhetherTheCheckMustRunAgain) {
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
  other.letters[0].file = "Q.xml";
  EXPECT_FALSE(SameCollisionInput(fixture_, other));
  other = fixture_;
  other.letters.pop_back();
  EXPECT_FALSE(SameCollisionInput(fixture_, other));
}

}  // namespace
}  // namespace dactyl::editor
