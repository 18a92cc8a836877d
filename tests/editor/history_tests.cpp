// SPDX-License-Identifier: MIT
// The editor's document model and undo history, without a window.
#include "dactyl/editor/alphabet_files.h"
#include "dactyl/editor/editor_state.h"
#include "dactyl/editor/history.h"

#include <gtest/gtest.h>

#include <random>

#include "dactyl/io/alphabet_io.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

Document FixtureDocument() { return Document(testing::LoadFixture(), testing::FixtureDir()); }

TEST(EditorStateTest, TheViewportFollowsTheTabTurnedToLastAndTheEditedLetter) {
  EditorState state;
  auto frame = [&](bool release, bool word) {
    state.release_tab = release;
    state.word_tab = word;
    state.ShowTabs();
    return state.workspace;
  };
  EXPECT_EQ(frame(false, false), Workspace::kLetter);
  EXPECT_EQ(frame(false, true), Workspace::kWord);  // The word tab opened.
  EXPECT_EQ(frame(false, true), Workspace::kWord);
  // A slider dragged with the word tab open: the letter is shown (it kept
  // showing the word, so the drag changed nothing on screen).
  state.ShowLetter();
  EXPECT_EQ(frame(false, true), Workspace::kLetter);
  EXPECT_EQ(frame(true, true), Workspace::kRelease);  // The release tab opened.
  EXPECT_EQ(frame(false, true), Workspace::kWord);    // Closed: the word tab's turn.
  EXPECT_EQ(frame(false, false), Workspace::kLetter);
}

TEST(HistoryTest, UndoAndRedoSelectWhatTheyChanged) {
  Document doc = FixtureDocument();
  History history;
  EditorState state;
  const LetterId a = doc.IdAt(0), c = doc.IdAt(2);
  // A slider on A's phase 2, a phase of C inserted, C deleted.
  history.Execute(doc, SetDof(a, 1, static_cast<int>(Dof::kWristX), 0, 20));
  history.Seal();
  const Gesture before = doc.FindLetter(c)->gesture;
  Gesture inserted = before;
  inserted.phases.insert(inserted.phases.begin() + 1, Phase{});
  history.Execute(doc, ReplaceGesture(c, before, inserted, "Insert phase"));
  history.Execute(doc, DeleteLetter(doc, c));
  state.letter = doc.IdAt(0);
  state.phase = 0;
  auto undo = [&] {
    Command::Touched touched;
    EXPECT_TRUE(history.Undo(doc, &touched));
    state.SelectTouched(doc, touched);
  };
  auto redo = [&] {
    Command::Touched touched;
    EXPECT_TRUE(history.Redo(doc, &touched));
    state.SelectTouched(doc, touched);
  };
  undo();  // C is back: it is selected.
  EXPECT_EQ(state.letter, c);
  undo();  // The inserted phase goes: the phase now at its place.
  EXPECT_EQ(state.letter, c);
  EXPECT_EQ(state.phase, 1);
  undo();  // A's wrist, on phase 2.
  EXPECT_EQ(state.letter, a);
  EXPECT_EQ(state.phase, 1);
  state.workspace = Workspace::kWord;
  redo();
  EXPECT_EQ(state.letter, a);
  EXPECT_EQ(state.workspace, Workspace::kLetter);  // Shown, whatever tab was open.
  redo();                                          // The inserted phase, selected.
  EXPECT_EQ(state.letter, c);
  EXPECT_EQ(state.phase, 1);
  redo();  // C deleted: the selection falls back to a letter that exists.
  EXPECT_NE(doc.FindLetter(state.letter), nullptr);
  EXPECT_NE(state.letter, c);
}

TEST(HistoryTest, AValuePastItsLimitIsTakenAsTheLimit) {
  Document doc = FixtureDocument();
  History history;
  const LetterId a = doc.IdAt(0);
  const int pip = static_cast<int>(Dof::kIndex2x);
  history.Execute(doc, SetDof(a, 0, pip, doc.FindLetter(a)->gesture.phases[0][pip], 500));
  EXPECT_EQ(doc.FindLetter(a)->gesture.phases[0][pip], GetDofInfo(pip).max);
  history.Execute(doc, SetDof(a, 1, pip, 0, -1e30f));
  EXPECT_EQ(doc.FindLetter(a)->gesture.phases[1][pip], GetDofInfo(pip).min);
}

TEST(HistoryTest, ASliderDragIsOneStep) {
  Document doc = FixtureDocument();
  History history;
  const LetterId a = doc.IdAt(0);
  float value = doc.FindLetter(a)->gesture.phases[0][Dof::kWristX];
  for (float v : {1.f, 2.f, 5.f, 9.f}) {
    history.Execute(doc, SetDof(a, 0, static_cast<int>(Dof::kWristX), value, v));
    value = v;
  }
  history.Seal();  // The slider was released.
  EXPECT_EQ(history.size(), 1);
  EXPECT_EQ(doc.FindLetter(a)->gesture.phases[0][Dof::kWristX], 9);
  EXPECT_EQ(history.UndoLabel(), "Wrist flexion");  // The slider's name.
  history.Execute(doc, SetDof(a, 0, static_cast<int>(Dof::kWristX), 9, 12));
  EXPECT_EQ(history.size(), 2);
  ASSERT_TRUE(history.Undo(doc));
  ASSERT_TRUE(history.Undo(doc));
  EXPECT_EQ(doc.FindLetter(a)->gesture.phases[0][Dof::kWristX], 0);
  EXPECT_FALSE(history.Undo(doc));
  ASSERT_TRUE(history.Redo(doc));
  EXPECT_EQ(doc.FindLetter(a)->gesture.phases[0][Dof::kWristX], 9);
}

TEST(HistoryTest, DifferentDofsDoNotMerge) {
  Document doc = FixtureDocument();
  History history;
  history.Execute(doc, SetDof(doc.IdAt(0), 0, 3, 0, 5));
  history.Execute(doc, SetDof(doc.IdAt(0), 0, 4, 0, 5));
  EXPECT_EQ(history.size(), 2);
}

TEST(HistoryTest, DirtyFollowsTheSavedState) {
  Document doc = FixtureDocument();
  History history;
  EXPECT_FALSE(history.IsDirty());
  history.Execute(doc, SetDof(doc.IdAt(1), 0, 4, 0, 10));
  EXPECT_TRUE(history.IsDirty());
  history.MarkSaved();
  EXPECT_FALSE(history.IsDirty());
  // A drag after saving does not merge into the saved step.
  history.Execute(doc, SetDof(doc.IdAt(1), 0, 4, 10, 20));
  EXPECT_TRUE(history.IsDirty());
  history.Undo(doc);
  EXPECT_FALSE(history.IsDirty());
  EXPECT_EQ(doc.FindLetter(doc.IdAt(1))->gesture.phases[0][4], 10);
  history.Undo(doc);
  EXPECT_TRUE(history.IsDirty());
  // A new branch after undoing past the save can never be clean again.
  history.Execute(doc, SetDof(doc.IdAt(1), 0, 5, 0, 1));
  EXPECT_TRUE(history.IsDirty());
}

TEST(HistoryTest, LetterIdsSurviveDeletesAndUndo) {
  Document doc = FixtureDocument();
  History history;
  const LetterId b = doc.IdAt(1);
  const LetterId c = doc.IdAt(2);
  history.Execute(doc, DeleteLetter(doc, b));
  EXPECT_EQ(doc.IndexOf(b), -1);
  EXPECT_EQ(doc.IndexOf(c), 1);
  history.Execute(doc, SetDof(c, 0, 4, 0, 7));  // Edit another letter.
  history.Undo(doc);
  history.Undo(doc);
  EXPECT_EQ(doc.IndexOf(b), 1);
  EXPECT_EQ(doc.FindLetter(b)->name, "B");
  EXPECT_EQ(doc, FixtureDocument());
}

// A random edit of `doc` (through commands only).
std::unique_ptr<Command> RandomEdit(const Document& doc, std::mt19937& rng) {
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const LetterId id = doc.IdAt(pick(doc.letter_count()));
  const Letter& letter = *doc.FindLetter(id);
  const Gesture& g = letter.gesture;
  switch (pick(7)) {
    case 0:
    case 1: {
      const int phase = pick(static_cast<int>(g.phases.size()));
      const int dof = pick(kDofCount);
      const DofInfo& info = GetDofInfo(dof);
      return SetDof(id, phase, dof, g.phases[phase][dof],
                    std::uniform_real_distribution<float>(info.min, info.max)(rng));
    }
    case 2: {  // Insert a phase (a copy of one).
      Gesture after = g;
      const int at = pick(static_cast<int>(g.phases.size()));
      after.phases.insert(after.phases.begin() + at, g.phases[at]);
      return ReplaceGesture(id, g, after, "Duplicate phase");
    }
    case 3: {  // Delete a phase, keeping two.
      Gesture after = g;
      if (after.phases.size() > 2)
        after.phases.erase(after.phases.begin() + pick(static_cast<int>(g.phases.size())));
      return ReplaceGesture(id, g, after, "Delete phase");
    }
    case 4: {
      Letter copy = letter;
      copy.name = letter.name + "x";
      copy.file = copy.name + ".xml";
      return AddLetter(pick(doc.letter_count() + 1), copy);
    }
    case 5:
      if (doc.letter_count() > 3) return DeleteLetter(doc, id);
      return RenameLetter(doc, id, letter.name + "r", letter.name + "r.xml");
    default: {
      const std::string& to = doc.alphabet().letters[pick(doc.letter_count())].name;
      const bool skipped = doc.alphabet().release_table.IsSkipped(letter.name, to);
      return SetReleaseSkip(letter.name, to, skipped, !skipped);
    }
  }
}

TEST(HistoryTest, RandomEditsUndoToTheOriginalAndRedoToTheEdited) {
  std::mt19937 rng(2026);
  for (int round = 0; round < 5; ++round) {
    Document doc = FixtureDocument();
    const Document original = doc;
    History history;
    for (int i = 0; i < 400; ++i) {
      history.Execute(doc, RandomEdit(doc, rng));
      if (rng() % 3 == 0) history.Seal();
    }
    const Document edited = doc;
    EXPECT_NE(edited, original);
    while (history.Undo(doc)) {
    }
    EXPECT_EQ(doc, original) << "round " << round;
    while (history.Redo(doc)) {
    }
    EXPECT_EQ(doc, edited) << "round " << round;
  }
}

TEST(DocumentTest, SavingWritesOnlyTheChangedLetter) {
  testing::TempDir dir;
  ASSERT_EQ(std::system(("cp -r '" + testing::FixtureDir() + "/.' '" + dir.path() + "'").c_str()),
            0);
  FileStamps stamps;
  Document doc(*LoadAlphabet(dir.path(), &stamps).value, dir.path());
  AlphabetFiles files(doc, stamps);  // The editor's save.
  History history;
  history.Execute(doc, SetDof(doc.IdAt(0), 0, 4, 0, 33));
  const AlphabetFiles::Outcome out = files.Save(doc, false);
  ASSERT_TRUE(out.saved()) << out.problems.ToString();
  EXPECT_EQ(out.written, std::vector<std::string>{doc.alphabet().letters[0].file});
  history.MarkSaved();
  const Result<Alphabet> back = LoadAlphabet(dir.path());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.value->letters[0].gesture.phases[0][4], 33);
  EXPECT_FALSE(history.IsDirty());
}

}  // namespace
}  // namespace dactyl::editor

#include "dactyl/editor/recovery.h"

namespace dactyl::editor {
namespace {

TEST(RecoveryTest, WritesReadsAndRemovesARecoveredAlphabet) {
  testing::TempDir root;
  const Recovery recovery(root.path());
  Alphabet edited = testing::LoadFixture();
  edited.letters[0].gesture.phases[0][Dof::kWristX] = 42;
  EXPECT_FALSE(recovery.Read(testing::FixtureDir()).has_value());
  ASSERT_FALSE(recovery.Write(testing::FixtureDir(), edited).HasErrors());
  const std::optional<Alphabet> back = recovery.Read(testing::FixtureDir());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->letters[0].gesture.phases[0][Dof::kWristX], 42);
  // The user's folder is untouched.
  EXPECT_EQ(LoadAlphabet(testing::FixtureDir()).value->letters[0].gesture.phases[0][Dof::kWristX],
            0);
  // Another alphabet has no recovery.
  EXPECT_FALSE(recovery.Read(testing::TestData("broken_alphabet")).has_value());
  recovery.Remove(testing::FixtureDir());
  EXPECT_FALSE(recovery.Read(testing::FixtureDir()).has_value());
}

}  // namespace
}  // namespace dactyl::editor

#include "dactyl/editor/user_paths.h"

namespace dactyl::editor {
namespace {

TEST(UserPathsTest, FollowTheXdgVariablesAndCreateFolders) {
  testing::TempDir dir;
  setenv("XDG_CONFIG_HOME", dir.path().c_str(), 1);
  setenv("XDG_STATE_HOME", (dir.path() + "/state").c_str(), 1);
  EXPECT_EQ(UserConfigDir(), dir.path() + "/dactyl");
  EXPECT_EQ(UserStateDir(), dir.path() + "/state/dactyl");
  unsetenv("XDG_CONFIG_HOME");
  unsetenv("XDG_STATE_HOME");
  EXPECT_TRUE(MakeDirs(dir.File("a/b/c")));
  EXPECT_TRUE(MakeDirs(dir.File("a/b/c")));  // Already there.
  testing::WriteAll(dir.File("file"), "x");
  EXPECT_FALSE(MakeDirs(dir.File("file")));  // A file is not a folder.
}

}  // namespace
}  // namespace dactyl::editor
