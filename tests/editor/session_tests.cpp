// SPDX-License-Identifier: MIT
// The session apart from any window: opening (and refusing) folders, the
// recent list, saving only what changed, new alphabets and crash recovery.
#include "dactyl/editor/session.h"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dactyl/editor/user_paths.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

using testing::ReadAll;
using testing::TempDir;
using testing::WriteAll;

// The user's config (recent.txt) and the recoveries in a temporary folder.
class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("XDG_CONFIG_HOME", home_.File("config").c_str(), 1);
    unsetenv("DACTYL_RECOVERY_DIR");
  }
  void TearDown() override { unsetenv("XDG_CONFIG_HOME"); }

  std::string RecoveryRoot() const { return home_.File("recovery"); }
  // A copy of the fixture alphabet in a folder of its own.
  std::string CopyOfFixture(const std::string& name) {
    const std::string dir = folders_.File(name);
    std::system(("mkdir -p '" + dir + "' && cp -r '" + testing::FixtureDir() + "/.' '" + dir + "'")
                    .c_str());
    return dir;
  }
  static void Open(Session& session, const std::string& dir) {
    std::string why;
    ASSERT_TRUE(session.Open(dir, &why)) << why;
  }
  static LetterId Id(const Session& session, const std::string& name) {
    return session.doc().IdAt(session.doc().alphabet().FindLetter(name));
  }
  // Bends the first phase's index finger of `name`: one undo step.
  static void Bend(Session& session, const std::string& name, float value) {
    const Letter* l = session.doc().FindLetter(Id(session, name));
    const int dof = static_cast<int>(Dof::kIndex1x);
    session.Execute(SetDof(Id(session, name), 0, dof, l->gesture.phases[0][dof], value));
    session.history().Seal();
  }

  TempDir home_;
  TempDir folders_;
};

TEST_F(SessionTest, AMissingFolderLeavesTheOpenAlphabetAsItWas) {
  Session session(RecoveryRoot());
  const std::string dir = CopyOfFixture("a");
  Open(session, dir);
  Bend(session, "B", 40);
  const Gesture bent = session.doc().FindLetter(Id(session, "B"))->gesture;
  const size_t letters = session.doc().alphabet().letters.size();
  std::string why;
  EXPECT_FALSE(session.Open(folders_.File("missing"), &why));
  EXPECT_NE(why.find(folders_.File("missing")), std::string::npos) << why;
  EXPECT_EQ(session.doc().dir(), dir);
  EXPECT_EQ(session.doc().alphabet().letters.size(), letters);
  EXPECT_EQ(session.doc().FindLetter(Id(session, "B"))->gesture, bent);
  EXPECT_TRUE(session.dirty());  // The edit is still there, and undoable.
  EXPECT_TRUE(session.Undo());
  // A folder without a readable manifest is refused the same way.
  const std::string empty = folders_.File("empty");
  std::system(("mkdir -p '" + empty + "'").c_str());
  EXPECT_FALSE(session.Open(empty, &why));
  EXPECT_EQ(session.doc().dir(), dir);
  // Neither went into the recent list.
  EXPECT_EQ(session.recent(), std::vector<std::string>{dir});
}

TEST_F(SessionTest, RecentListIsNewestFirstOnceEachAndKept) {
  const std::string a = CopyOfFixture("a"), b = CopyOfFixture("b"), c = CopyOfFixture("c");
  {
    Session session(RecoveryRoot());
    Open(session, a);
    Open(session, b);
    Open(session, a);
    EXPECT_EQ(session.recent(), (std::vector<std::string>{a, b}));
  }
  EXPECT_EQ(ReadAll(UserConfigDir() + "/recent.txt"), a + "\n" + b + "\n");
  // The next session starts from the file.
  Session next(RecoveryRoot());
  Open(next, c);
  EXPECT_EQ(next.recent(), (std::vector<std::string>{c, a, b}));
  // At most 8 are kept: the oldest go.
  std::string many;
  for (int i = 0; i < 10; ++i) many += "/old/" + std::to_string(i) + "\n";
  WriteAll(UserConfigDir() + "/recent.txt", many);
  Open(next, a);
  ASSERT_EQ(next.recent().size(), 8u);
  EXPECT_EQ(next.recent()[0], a);
  EXPECT_EQ(next.recent()[7], "/old/6");
}

TEST_F(SessionTest, ReopensAnEntryOfTheRecentListItself) {
  // File -> Open recent hands Open() an entry of the very list it changes.
  const std::string a = CopyOfFixture("a"), b = CopyOfFixture("b");
  Session session(RecoveryRoot());
  Open(session, a);
  Open(session, b);
  ASSERT_EQ(session.recent()[1], a);
  Open(session, session.recent()[1]);
  EXPECT_EQ(session.doc().dir(), a);
  EXPECT_EQ(session.recent(), (std::vector<std::string>{a, b}));
  Open(session, session.recent()[0]);  // The front entry, erased and put back.
  EXPECT_EQ(session.doc().dir(), a);
  EXPECT_EQ(session.recent(), (std::vector<std::string>{a, b}));
}

TEST_F(SessionTest, SaveWritesOnlyTheChangedLetter) {
  const std::string dir = CopyOfFixture("a");
  // Files the editor would write differently (spacing) show whether a save
  // touched them.
  const std::string a_xml = ReadAll(dir + "/A.xml") + "\n<!-- by hand -->\n";
  WriteAll(dir + "/A.xml", a_xml);
  const std::string manifest = ReadAll(dir + "/alphabet.json") + "\n\n";
  WriteAll(dir + "/alphabet.json", manifest);
  Session session(RecoveryRoot());
  Open(session, dir);
  Bend(session, "B", 40);
  EXPECT_TRUE(session.LetterDirty(Id(session, "B")));
  EXPECT_FALSE(session.LetterDirty(Id(session, "A")));
  const std::string b_before = ReadAll(dir + "/B.xml");
  const Session::SaveResult saved = session.Save();
  EXPECT_EQ(saved.kind, Session::SaveResult::Kind::kSaved);
  EXPECT_EQ(saved.status, "Saved B.xml");
  EXPECT_NE(ReadAll(dir + "/B.xml"), b_before);
  EXPECT_EQ(ReadAll(dir + "/A.xml"), a_xml);
  EXPECT_EQ(ReadAll(dir + "/alphabet.json"), manifest);
  EXPECT_FALSE(session.dirty());
  EXPECT_FALSE(session.LetterDirty(Id(session, "B")));
  EXPECT_EQ(session.Save().status, "Nothing changed to save");
}

TEST_F(SessionTest, SaveWaitsForTheAnswerWhenTheFileChangedOnDisk) {
  const std::string dir = CopyOfFixture("a");
  Session session(RecoveryRoot());
  Open(session, dir);
  Bend(session, "B", 40);
  const std::string theirs = ReadAll(dir + "/B.xml") + "\n<!-- another program -->\n";
  WriteAll(dir + "/B.xml", theirs);
  const Session::SaveResult saved = session.Save();
  EXPECT_EQ(saved.kind, Session::SaveResult::Kind::kConflict);
  EXPECT_EQ(saved.status, "Not saved yet: B.xml changed on disk");
  EXPECT_EQ(ReadAll(dir + "/B.xml"), theirs);
  ASSERT_TRUE(session.FindDiskChanges(true));
  EXPECT_TRUE(session.disk_at_save());
  ASSERT_EQ(session.disk_changes().size(), 1u);
  EXPECT_EQ(session.disk_changes()[0].file, "B.xml");
  EXPECT_TRUE(session.disk_changes()[0].edited_here);
  EXPECT_NE(session.DiskDiff({"B.xml"}).find("another program"), std::string::npos);
  session.KeepMine({"B.xml"});
  session.EndDiskQuestion();
  EXPECT_FALSE(session.disk_at_save());
  EXPECT_EQ(session.Save().kind, Session::SaveResult::Kind::kSaved);
  EXPECT_NE(ReadAll(dir + "/B.xml"), theirs);
  EXPECT_FALSE(session.FindDiskChanges(false));
}

TEST_F(SessionTest, CreatesACopyOrABlankAlphabet) {
  const std::string dir = CopyOfFixture("a");
  Session session(RecoveryRoot());
  Open(session, dir);
  const Alphabet original = session.doc().alphabet();
  ReferenceImage photo;  // A's reference photo, in the alphabet's folder.
  photo.image = "photos/a.png";
  session.Execute(SetReference(Id(session, "A"), std::nullopt, photo, "Set reference image"));

  const std::string copy = folders_.File("copy/of/it");
  ASSERT_FALSE(session.CreateAlphabet(copy, true).HasErrors());
  EXPECT_EQ(session.doc().dir(), dir);  // Created, not opened.
  Open(session, copy);
  // The copy shows the same photo, its path now from the copy's folder.
  const ReferenceImage* copied = session.doc().Reference(Id(session, "A"));
  ASSERT_NE(copied, nullptr);
  auto normal = [](const std::string& path) {
    return std::filesystem::path(path).lexically_normal().string();
  };
  EXPECT_EQ(normal(ReferenceImagePath(copy, copied->image)),
            normal(ReferenceImagePath(dir, "photos/a.png")))
      << copied->image;
  EXPECT_EQ(session.doc().alphabet().name, "Copy of " + original.name);
  ASSERT_EQ(session.doc().alphabet().letters.size(), original.letters.size());
  for (size_t i = 0; i < original.letters.size(); ++i) {
    EXPECT_EQ(session.doc().alphabet().letters[i].gesture, original.letters[i].gesture);
  }

  const std::string blank = folders_.File("blank");
  ASSERT_FALSE(session.CreateAlphabet(blank, false).HasErrors());
  Open(session, blank);
  EXPECT_EQ(session.doc().alphabet().name, "New alphabet");
  EXPECT_TRUE(session.doc().alphabet().letters.empty());
  EXPECT_EQ(session.doc().alphabet().timing, original.timing);

  // Never over an alphabet.
  const Problems p = session.CreateAlphabet(dir, false);
  ASSERT_TRUE(p.HasErrors());
  EXPECT_NE(p[0].ToString().find("already holds an alphabet"), std::string::npos);
}

TEST_F(SessionTest, OffersTheRecoveryAfterACrash) {
  const std::string dir = CopyOfFixture("a");
  Gesture edited;
  {
    Session crashed(RecoveryRoot());
    Open(crashed, dir);
    EXPECT_FALSE(crashed.recovered().has_value());
    Bend(crashed, "B", 40);
    edited = crashed.doc().FindLetter(Id(crashed, "B"))->gesture;
    Alphabet settings = crashed.doc().alphabet();
    settings.timing.hold = 0.5f;  // Edit -> Alphabet settings.
    crashed.Execute(ReplaceSettings(crashed.doc(), settings, "Alphabet settings"));
    ReferenceImage photo;  // A reference image set on B.
    photo.image = "photos/b.png";
    photo.placement = ReferencePlacement::kBeside;
    crashed.Execute(SetReference(Id(crashed, "B"), std::nullopt, photo, "Set reference image"));
    crashed.Autosave(1);  // Not yet: every 20 s.
    EXPECT_FALSE(Recovery(RecoveryRoot()).Read(dir).has_value());
    crashed.Autosave(60);
  }  // Gone without saving or closing: a crash.
  Session next(RecoveryRoot());
  Open(next, dir);
  ASSERT_TRUE(next.recovered().has_value());
  EXPECT_FALSE(next.dirty());
  const Gesture on_disk = next.doc().FindLetter(Id(next, "B"))->gesture;
  next.RestoreRecovery();
  EXPECT_FALSE(next.recovered().has_value());
  EXPECT_EQ(next.doc().FindLetter(Id(next, "B"))->gesture, edited);
  EXPECT_EQ(next.doc().alphabet().timing.hold, 0.5f);                 // The settings came back too,
  const ReferenceImage* photo = next.doc().Reference(Id(next, "B"));  // and B's photo.
  ASSERT_NE(photo, nullptr);
  EXPECT_EQ(photo->image, "photos/b.png");
  EXPECT_EQ(photo->placement, ReferencePlacement::kBeside);
  EXPECT_TRUE(next.dirty());
  EXPECT_TRUE(next.Undo());  // The photo and the settings, a step each.
  EXPECT_EQ(next.doc().Reference(Id(next, "B")), nullptr);
  EXPECT_TRUE(next.Undo());
  EXPECT_TRUE(next.Undo());  // It came back as an ordinary edit.
  EXPECT_EQ(next.doc().FindLetter(Id(next, "B"))->gesture, on_disk);
  // A save removes the recovery: nothing is offered next time.
  EXPECT_TRUE(next.Redo());
  EXPECT_EQ(next.Save().kind, Session::SaveResult::Kind::kSaved);
  Session after(RecoveryRoot());
  Open(after, dir);
  EXPECT_FALSE(after.recovered().has_value());
}

TEST_F(SessionTest, EveryEditUndoAndRedoIsCountedAndReported) {
  Session session(RecoveryRoot());
  Open(session, CopyOfFixture("a"));
  int reported = 0;
  session.set_on_change([&] { ++reported; });
  Bend(session, "B", 40);
  EXPECT_TRUE(session.Undo());
  EXPECT_FALSE(session.Undo());  // Nothing left: neither counted nor reported.
  EXPECT_TRUE(session.Redo());
  EXPECT_EQ(reported, 3);
  EXPECT_EQ(session.changes(), 3);
}

}  // namespace
}  // namespace dactyl::editor
