// SPDX-License-Identifier: MIT
// File -> Import pose apart from any window: the fitted pose lands in the
// chosen phase as one undo step, the hand's place kept; bad files and bad
// phases give a message and no command.
#include "dactyl/editor/pose_import.h"

#include <gtest/gtest.h>

#include "dactyl/editor/history.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

TEST(PoseImportTest, TheFitLandsInThePhaseAsOneUndoStep) {
  Document doc(testing::LoadFixture(), testing::FixtureDir());
  const HandModel model = testing::LoadBundledHand();
  const LetterId a = doc.IdAt(doc.alphabet().FindLetter("A"));
  const Gesture before = doc.FindLetter(a)->gesture;
  Gesture moved = before;
  moved.phases[0][Dof::kHandTx] = 4;  // A place of its own, to be kept.
  History history;
  history.Execute(doc, ReplaceGesture(a, before, moved, "move"));
  history.Seal();
  PoseImport imported =
      ImportPose(doc, a, 0, model, testing::SourcePath("tests/data/landmarks/W_world.json"));
  ASSERT_NE(imported.command, nullptr) << imported.problems.ToString();
  EXPECT_LT(imported.fit.rms, 0.004f);
  EXPECT_EQ(imported.summary.rfind("Imported the pose into A, phase 1: rms ", 0), 0u)
      << imported.summary;
  history.Execute(doc, std::move(imported.command));
  const Phase& now = doc.FindLetter(a)->gesture.phases[0];
  EXPECT_NEAR(now[Dof::kPinky1x], 96.4f, 3);  // W's bent little finger.
  EXPECT_NEAR(now[Dof::kRing1z], -14, 3);
  EXPECT_EQ(now[Dof::kHandTx], 4);
  EXPECT_EQ(doc.FindLetter(a)->gesture.phases[1], before.phases[1]);  // Only that phase.
  ASSERT_TRUE(history.Undo(doc));
  EXPECT_EQ(doc.FindLetter(a)->gesture, moved);
}

TEST(PoseImportTest, BadFilesAndPhasesGiveAMessageAndNoCommand) {
  const Document doc(testing::LoadFixture(), testing::FixtureDir());
  const HandModel model = testing::LoadBundledHand();
  const LetterId a = doc.IdAt(doc.alphabet().FindLetter("A"));
  const std::string w = testing::SourcePath("tests/data/landmarks/W_world.json");
  PoseImport missing = ImportPose(doc, a, 0, model, "/nonexistent/hand.json");
  EXPECT_EQ(missing.command, nullptr);
  EXPECT_NE(missing.problems.ToString().find("/nonexistent/hand.json"), std::string::npos);
  EXPECT_EQ(ImportPose(doc, a, 7, model, w).command, nullptr);
  EXPECT_EQ(ImportPose(doc, a, -1, model, w).command, nullptr);
  EXPECT_EQ(ImportPose(doc, 9999, 0, model, w).command, nullptr);
  const std::string gesture = testing::FixtureDir() + "/A.xml";  // Not landmarks.
  PoseImport wrong = ImportPose(doc, a, 0, model, gesture);
  EXPECT_EQ(wrong.command, nullptr);
  EXPECT_TRUE(wrong.problems.HasErrors());
}

}  // namespace
}  // namespace dactyl::editor
