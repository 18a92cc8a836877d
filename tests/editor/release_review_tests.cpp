// SPDX-License-Identifier: MIT
// The release grid's model: the suggestion per cell, the counts against
// the document's table, filters, applying the suggestion as one undoable
// step. No window.
#include "dactyl/editor/release_review.h"

#include <gtest/gtest.h>

#include "dactyl/editor/command.h"
#include "dactyl/editor/history.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

class ReleaseReviewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    alphabet_ = testing::LoadFixture();
  }
  int Index(const std::string& name) const { return alphabet_.FindLetter(name); }
  HandModel model_;
  Alphabet alphabet_;
};

TEST_F(ReleaseReviewTest, CellsAndCountsFollowTheSuggestionAndTheTable) {
  ReleaseReview review(model_);
  review.Update(alphabet_);
  ASSERT_EQ(review.size(), 10);
  const ReleaseReview::Counts c = review.Count(alphabet_);
  EXPECT_EQ(c.pairs, 100);
  EXPECT_EQ(c.skipped, 7);  // The fixture's table.
  EXPECT_EQ(c.suggested_skips, 26);
  EXPECT_EQ(c.suggested_partial, 3);  // Its crude gestures leave few ways.
  EXPECT_EQ(c.disagreements, 33);
  EXPECT_EQ(c.stuck, 74);
  EXPECT_NEAR(c.SkippedPercent(), 7.0, 1e-9);
  const ReleaseSuggestion* bb = review.At(Index("B"), Index("B"));
  ASSERT_NE(bb, nullptr);
  EXPECT_TRUE(bb->skip());
  EXPECT_EQ(review.At(-1, 0), nullptr);
  EXPECT_EQ(review.At(0, 10), nullptr);
}

TEST_F(ReleaseReviewTest, AReviewNamesOnlyTheLettersItWasMadeFor) {
  ReleaseReview review(model_);
  review.Update(alphabet_);
  EXPECT_TRUE(review.MadeFor(alphabet_));
  Alphabet deleted = alphabet_;
  deleted.letters.erase(deleted.letters.begin());
  deleted.letters.push_back(alphabet_.letters[0]);  // Same count, shifted rows.
  EXPECT_FALSE(review.MadeFor(deleted));
  Alphabet renamed = alphabet_;
  renamed.letters[3].name = "Q2";
  EXPECT_FALSE(review.MadeFor(renamed));
  Alphabet retimed = alphabet_;
  retimed.timing.hold = 1;
  retimed.release_table.SetSkipped("A", "C", true);
  EXPECT_TRUE(review.MadeFor(retimed));
}

TEST_F(ReleaseReviewTest, FiltersShowDisagreementsAndCollisions) {
  ReleaseReview review(model_);
  review.Update(alphabet_);
  const int a = Index("A"), b = Index("B");
  EXPECT_TRUE(review.Shows(alphabet_, a, b, ReleaseFilter::kAll));
  EXPECT_TRUE(review.Shows(alphabet_, a, b, ReleaseFilter::kCollides));
  const bool disagrees = alphabet_.release_table.IsSkipped("A", "B") != review.At(a, b)->skip();
  EXPECT_EQ(review.Shows(alphabet_, a, b, ReleaseFilter::kDisagrees), disagrees);
  EXPECT_FALSE(review.Shows(alphabet_, Index("B"), Index("B"), ReleaseFilter::kCollides));
  int shown = 0;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) shown += review.Shows(alphabet_, i, j, ReleaseFilter::kDisagrees);
  }
  EXPECT_EQ(shown, review.Count(alphabet_).disagreements);
}

TEST_F(ReleaseReviewTest, ApplyingTheSuggestionIsOneUndoableStep) {
  ReleaseReview review(model_);
  review.Update(alphabet_);
  Document doc(alphabet_, testing::FixtureDir());
  History history;
  const ReleaseTable before = doc.alphabet().release_table;
  history.Execute(doc, ReplaceReleaseTable(before, review.SuggestedTable(doc.alphabet()),
                                           "Apply the suggestion"));
  EXPECT_EQ(review.Count(doc.alphabet()).disagreements, 0);
  EXPECT_EQ(review.Count(doc.alphabet()).skipped, 26);
  ASSERT_TRUE(history.Undo(doc));
  EXPECT_EQ(doc.alphabet().release_table, before);
  ASSERT_TRUE(history.Redo(doc));
  EXPECT_EQ(review.Count(doc.alphabet()).skipped, 26);
}

TEST_F(ReleaseReviewTest, StuckTransitionsAreProblemsOfTheFirstLetter) {
  ReleaseReview review(model_);
  review.Update(alphabet_);
  const Problems p = review.StuckTransitions(alphabet_, "fx");
  EXPECT_EQ(p.size(), 74u);
  EXPECT_EQ(
      p[0].ToString().rfind("fx/A.xml: warning: A -> A collides even through the release: ", 0), 0u)
      << p[0].ToString();
  const std::string hover = review.Describe(alphabet_, Index("A"), Index("B"));
  EXPECT_NE(hover.find("Direct (release skipped): thumb_2 / index_1 11.7 mm"), std::string::npos)
      << hover;
}

}  // namespace
}  // namespace dactyl::editor
