// SPDX-License-Identifier: MIT
// The Tune release button's worker apart from any window: the tuned
// release comes back once as one undoable command; a letter edited while
// it was tuned, or already free, gets a message and no command.
#include "dactyl/editor/release_tuner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "dactyl/editor/history.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

void WaitFor(const ReleaseTuner& tuner) {
  for (int i = 0; i < 6000 && tuner.busy(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(tuner.busy());
}

// The fixture, whose C is reached by 5 letters only through a collision.
class ReleaseTunerTest : public ::testing::Test {
 protected:
  const HandModel model = testing::LoadBundledHand();
  Document doc{testing::LoadFixture(), testing::FixtureDir()};
  const LetterId c = doc.IdAt(doc.alphabet().FindLetter("C"));
  const Gesture before = doc.FindLetter(c)->gesture;
  ReleaseTuner tuner{model};
};

TEST_F(ReleaseTunerTest, ABetterReleaseComesBackOnceAsOneUndoStep) {
  ASSERT_TRUE(tuner.Start(doc, c, 200));
  EXPECT_FALSE(tuner.Start(doc, c, 200));  // One run at a time.
  WaitFor(tuner);
  std::optional<ReleaseTuner::Outcome> out = tuner.Poll(doc);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->summary.rfind("C's release: 5 -> 4 letters", 0), 0u) << out->summary;
  ASSERT_NE(out->command, nullptr);
  EXPECT_EQ(out->command->Label(), "Tune release of C");
  EXPECT_FALSE(tuner.Poll(doc).has_value());  // Delivered once.
  History history;
  history.Execute(doc, std::move(out->command));
  const Gesture& tuned = doc.FindLetter(c)->gesture;
  EXPECT_NE(tuned.Release(), before.Release());
  EXPECT_EQ(tuned.Hold(), before.Hold());  // Only the release.
  ASSERT_TRUE(history.Undo(doc));
  EXPECT_EQ(doc.FindLetter(c)->gesture, before);
}

TEST_F(ReleaseTunerTest, ALetterEditedMeanwhileIsLeftAlone) {
  ASSERT_TRUE(tuner.Start(doc, c, 200));
  Gesture edited = before;
  edited.phases[0][Dof::kIndex1x] += 5;
  History history;
  history.Execute(doc, ReplaceGesture(c, before, edited, "edit"));
  WaitFor(tuner);
  std::optional<ReleaseTuner::Outcome> out = tuner.Poll(doc);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->command, nullptr);
  EXPECT_NE(out->summary.find("changed while its release was tuned"), std::string::npos);
  EXPECT_EQ(doc.FindLetter(c)->gesture, edited);
}

TEST_F(ReleaseTunerTest, AFreeLetterNeedsNothing) {
  const LetterId a = doc.IdAt(doc.alphabet().FindLetter("A"));
  EXPECT_FALSE(tuner.Start(doc, -7, 200));  // No such letter.
  ASSERT_TRUE(tuner.Start(doc, a, 200));
  WaitFor(tuner);
  std::optional<ReleaseTuner::Outcome> out = tuner.Poll(doc);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->command, nullptr);
  EXPECT_NE(out->summary.find("already free"), std::string::npos) << out->summary;
}

TEST_F(ReleaseTunerTest, DestroyedWhileTuningWaitsForTheRun) {
  {
    ReleaseTuner other(model);
    ASSERT_TRUE(other.Start(doc, c, 200));
  }  // Joins: a thread left joinable would end the program (std::terminate).
  SUCCEED();
}

}  // namespace
}  // namespace dactyl::editor
