// SPDX-License-Identifier: MIT
// What the viewport plays, apart from any window: its caption, the word
// preview's clock, and the letter respelled after an edit.
#include "dactyl/editor/preview.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "dactyl/editor/history.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

// The fixture alphabet in a document, with its preview.
struct Previewed {
  Document doc{testing::LoadFixture(), testing::FixtureDir()};
  History history;
  long changes = 0;
  EditorState state;
  Preview preview{doc.alphabet()};

  Previewed() { state.Clamp(doc); }
  LetterId Id(const std::string& name) const { return doc.IdAt(doc.alphabet().FindLetter(name)); }
  void Select(const std::string& name) {
    state.letter = Id(name);
    state.phase = doc.FindLetter(state.letter)->gesture.HoldIndex();
  }
  void Advance(float dt) { preview.Advance(doc, state, changes, dt); }
  std::string Caption() const { return preview.Caption(doc, state); }
};

TEST(PreviewTest, CaptionSaysWhatPlays) {
  Previewed p;
  p.Select("B");
  p.Advance(0);
  const Gesture& b = p.doc.FindLetter(p.Id("B"))->gesture;
  EXPECT_EQ(p.Caption(), "Letter B, phase " + std::to_string(b.HoldIndex() + 1) + " (hold)");
  p.state.phase = static_cast<int>(b.phases.size()) - 1;
  EXPECT_EQ(p.Caption(), "Letter B, phase " + std::to_string(b.phases.size()) + " (release)");
  p.state.time = 0.25f;
  EXPECT_EQ(p.Caption(), "Letter B, playing, 0.25 s");
  p.state.time = 0;

  // The release workspace shows the letter until a cell is chosen.
  p.state.workspace = Workspace::kRelease;
  p.Advance(0);
  EXPECT_EQ(p.preview.Shown(p.state), Workspace::kLetter);
  EXPECT_EQ(p.Caption().rfind("Letter B, phase", 0), 0u) << p.Caption();
  p.state.release_from = p.Id("A");
  p.state.release_to = p.Id("B");
  p.Advance(0);
  EXPECT_EQ(p.preview.Shown(p.state), Workspace::kRelease);
  EXPECT_EQ(p.Caption(), "Transition A -> B, release skipped, 0.00 s");
  p.state.preview_kind = TransitionKind::kRelease;
  p.state.release_tab = true;
  p.Advance(0.5f);
  EXPECT_EQ(p.Caption(), "Transition A -> B, through the release, 0.50 s");
  p.state.preview_kind = TransitionKind::kPartial;
  p.state.preview_partial = {ChainBit(Chain::kThumb) | ChainBit(Chain::kPinky), 1, 0.5f,
                             Stagger::kNone};
  p.Advance(0);
  EXPECT_EQ(p.Caption(), "Transition A -> B, partial: thumb pinky, 0.50 s");

  p.state.workspace = Workspace::kWord;
  p.preview.word().SetText("abc");
  EXPECT_EQ(p.Caption(), "Word preview: \"abc\", 0.00 s");
  p.preview.word().SetText(std::string(50, 'a'));
  EXPECT_EQ(p.Caption(), "Word preview: \"" + std::string(40, 'a') + "...\", 0.00 s");

  p.state.workspace = Workspace::kLetter;
  p.state.letter = -1;
  EXPECT_EQ(p.Caption(), "No letter");
}

// The selected cell plays any of its three ways, as the speller plays an
// entry of that kind: through the via pose for a partial one.
TEST(PreviewTest, TheCellPlaysEachOfItsThreeKinds) {
  Previewed p;
  p.state.workspace = Workspace::kRelease;
  p.state.release_from = p.Id("C");
  p.state.release_to = p.Id("A");
  const PartialRelease partial{ChainBit(Chain::kIndex), 0.5f, 0.5f, Stagger::kLate};
  p.state.preview_partial = partial;
  std::map<TransitionKind, float> span;
  for (TransitionKind kind :
       {TransitionKind::kDirect, TransitionKind::kPartial, TransitionKind::kRelease}) {
    p.state.preview_kind = kind;
    p.Advance(0);
    span[kind] = p.preview.transition_span();
  }
  EXPECT_LT(span[TransitionKind::kDirect], span[TransitionKind::kRelease]);
  EXPECT_NE(span[TransitionKind::kPartial], span[TransitionKind::kDirect]);
  // The partial one passes the via pose.
  Alphabet a = p.doc.alphabet();
  a.release_table.SetPartial("C", "A", partial);
  const Timeline t = Spell("CA", a).timeline;
  ASSERT_TRUE(t.letters[0].partial);
  const TimelineKey& via = t.keys[t.letters[1].first_key - 1];
  p.state.preview_kind = TransitionKind::kPartial;
  p.Advance(0);
  p.state.transition_time = via.time - t.letters[0].hold_start;
  Phase pose;
  EXPECT_EQ(p.preview.SamplePose(p.doc, p.state, &pose), Workspace::kRelease);
  for (int i = 0; i < kDofCount; ++i) EXPECT_NEAR(pose[i], via.pose[i], 1e-3) << i;
}

TEST(PreviewTest, TheWordPlaysWhileItsTabIsOpen) {
  Previewed p;
  p.preview.word().SetText("cab");
  ASSERT_GT(p.preview.word().spelled().timeline.Duration(), 0.5f);
  p.Advance(0.25f);  // The tab is closed: the word waits.
  EXPECT_EQ(p.preview.word().time(), 0);
  // Open, it plays whatever the viewport shows (here the release table's
  // transition).
  p.state.word_tab = true;
  p.state.workspace = Workspace::kRelease;
  p.Advance(0.25f);
  p.Advance(0.25f);
  EXPECT_FLOAT_EQ(p.preview.word().time(), 0.5f);
  // Looped, it rests 0.8 s at the end (counted from the frame it ends in),
  // then starts again.
  while (!p.preview.word().finished()) p.Advance(0.25f);
  p.Advance(0.25f);
  p.Advance(0.25f);
  EXPECT_TRUE(p.preview.word().finished());
  p.Advance(0.25f);
  EXPECT_EQ(p.preview.word().time(), 0);
  // Closed, it stops where it is.
  p.state.word_tab = false;
  p.Advance(0.25f);
  EXPECT_EQ(p.preview.word().time(), 0);
}

TEST(PreviewTest, ALetterEditRespellsTheLetterTimeline) {
  Previewed p;
  p.Select("B");
  p.Advance(0);
  const Timeline before = p.preview.letter_timeline();
  ASSERT_FALSE(before.keys.empty());
  const int dof = static_cast<int>(Dof::kIndex1x);
  const Gesture& b = p.doc.FindLetter(p.Id("B"))->gesture;
  const float old_value = b.phases[0][dof];
  const float new_value = old_value > 45 ? 0.f : 90.f;
  p.history.Execute(p.doc, SetDof(p.Id("B"), 0, dof, old_value, new_value));
  // Spelled again only once the edit is counted.
  p.Advance(0);
  EXPECT_EQ(p.preview.letter_timeline().keys[0].pose, before.keys[0].pose);
  ++p.changes;
  p.Advance(0);
  EXPECT_FLOAT_EQ(p.preview.letter_timeline().keys[0].pose[dof],
                  p.doc.FindLetter(p.Id("B"))->gesture.phases[0][dof]);
  EXPECT_FALSE(p.preview.letter_timeline().keys[0].pose == before.keys[0].pose);
  // Another letter chosen is spelled at once.
  p.Select("C");
  p.Advance(0);
  EXPECT_EQ(p.preview.letter_timeline().letters.at(0).letter_id, p.doc.alphabet().FindLetter("C"));
}

TEST(PreviewTest, TheLetterPlaysAndLoopsInItsWorkspace) {
  Previewed p;
  p.Select("B");
  p.state.playing = true;
  p.Advance(0.1f);
  EXPECT_FLOAT_EQ(p.state.time, 0.1f);
  p.Advance(p.preview.letter_timeline().Duration());
  EXPECT_EQ(p.state.time, 0);  // Looped.
  EXPECT_TRUE(p.state.playing);
  p.state.loop = false;
  p.Advance(p.preview.letter_timeline().Duration() + 1);
  EXPECT_FLOAT_EQ(p.state.time, p.preview.letter_timeline().Duration());
  EXPECT_FALSE(p.state.playing);
}

}  // namespace
}  // namespace dactyl::editor
