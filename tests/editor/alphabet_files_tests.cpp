// SPDX-License-Identifier: MIT
// Saving from the editor: only what the author changed, never over what
// another program wrote meanwhile, and the files' roles, modes, owners and
// links kept.
#include "dactyl/editor/alphabet_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>

#include "dactyl/editor/history.h"
#include "dactyl/editor/text_diff.h"
#include "dactyl/io/gesture_io.h"
#include "dactyl/io/release_table_io.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

using testing::ReadAll;
using testing::TempDir;
using testing::WriteAll;

// A copy of the fixture alphabet in a temporary folder, opened as the
// editor opens it.
struct Opened {
  TempDir dir;
  Document doc;
  AlphabetFiles files;
  History history;

  Opened() {
    std::system(("cp -r '" + testing::FixtureDir() + "/.' '" + dir.path() + "'").c_str());
    Load();
  }
  void Load() {
    FileStamps stamps;
    Result<Alphabet> loaded = LoadAlphabet(dir.path(), &stamps);
    EXPECT_TRUE(loaded.value.has_value()) << loaded.problems.ToString();
    doc = Document(*loaded.value, dir.path());
    files = AlphabetFiles(doc, stamps);
  }
  LetterId Id(const std::string& name) const { return doc.IdAt(doc.alphabet().FindLetter(name)); }
  void Bend(const std::string& name, float value) {
    const Letter* l = doc.FindLetter(Id(name));
    const int dof = static_cast<int>(Dof::kIndex1x);
    history.Execute(doc, SetDof(Id(name), 0, dof, l->gesture.phases[0][dof], value));
    history.Seal();
  }
};

// Another program's edit of a letter file: its first phase's index flexion.
void BendOnDisk(const std::string& path, float value) {
  Result<Gesture> g = LoadGesture(path);
  ASSERT_TRUE(g.ok());
  g.value->phases[0][static_cast<int>(Dof::kIndex1x)] = value;
  WriteAll(path, FormatGesture(*g.value));
}

float IndexFlexionOnDisk(const std::string& path) {
  Result<Gesture> g = LoadGesture(path);
  EXPECT_TRUE(g.ok()) << g.problems.ToString();
  return g.value ? g.value->phases[0][static_cast<int>(Dof::kIndex1x)] : -1;
}

bool Contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

TEST(AlphabetFilesTest, ASaveWritesOnlyWhatTheAuthorChanged) {
  Opened o;
  o.Bend("A", 40);
  // Meanwhile another program changes B, the name and a release pair.
  BendOnDisk(o.dir.File("B.xml"), 55);
  std::string manifest = ReadAll(o.dir.File("alphabet.json"));
  manifest.replace(manifest.find("Test fixture"), 12, "Renamed elsewhere");
  WriteAll(o.dir.File("alphabet.json"), manifest);
  ReleaseTable table = o.doc.alphabet().release_table;
  table.SetSkipped("C", "E", true);
  WriteAll(o.dir.File("release.xml"), FormatReleaseTable(table));

  const AlphabetFiles::Outcome out = o.files.Save(o.doc, false);
  EXPECT_TRUE(out.saved()) << out.problems.ToString();
  EXPECT_EQ(out.written, std::vector<std::string>{"A.xml"});
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("A.xml")), 40);
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("B.xml")), 55);
  EXPECT_NE(ReadAll(o.dir.File("alphabet.json")).find("Renamed elsewhere"), std::string::npos);
  Result<ReleaseTable> on_disk = LoadReleaseTable(o.dir.File("release.xml"));
  ASSERT_TRUE(on_disk.ok());
  EXPECT_TRUE(on_disk.value->IsSkipped("C", "E"));
  // Nothing left to write: a second save writes nothing.
  EXPECT_TRUE(o.files.Save(o.doc, false).written.empty());
}

TEST(AlphabetFilesTest, TwoEditorsOnOneFolderKeepEachOthersLetters) {
  Opened first, second;
  std::system(("rm -rf '" + second.dir.path() + "'").c_str());
  // The second editor opens the first's folder.
  second.doc = Document(first.doc.alphabet(), first.dir.path());
  FileStamps stamps;
  LoadAlphabet(first.dir.path(), &stamps);
  second.files = AlphabetFiles(second.doc, stamps);
  first.Bend("A", 30);
  second.Bend("B", 60);
  EXPECT_TRUE(first.files.Save(first.doc, false).saved());
  EXPECT_TRUE(second.files.Save(second.doc, false).saved());
  EXPECT_EQ(IndexFlexionOnDisk(first.dir.File("A.xml")), 30);
  EXPECT_EQ(IndexFlexionOnDisk(first.dir.File("B.xml")), 60);
}

TEST(AlphabetFilesTest, AFileChangedOnDiskAndHereIsNotOverwrittenWithoutAsking) {
  Opened o;
  o.Bend("A", 40);
  o.Bend("B", 41);
  BendOnDisk(o.dir.File("A.xml"), 70);
  const std::vector<AlphabetFiles::External> external = o.files.ChangedOnDisk(o.doc);
  ASSERT_EQ(external.size(), 1u);
  EXPECT_EQ(external[0].file, "A.xml");
  EXPECT_TRUE(external[0].edited_here);

  AlphabetFiles::Outcome out = o.files.Save(o.doc, false);
  EXPECT_FALSE(out.saved());
  EXPECT_EQ(out.conflicts, std::vector<std::string>{"A.xml"});
  EXPECT_TRUE(out.written.empty());  // Not even B: nothing is written.
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("A.xml")), 70);
  EXPECT_NE(o.files.DiskText(o.doc, "A.xml"), o.files.OursText(o.doc, "A.xml"));

  // Keep mine: the next save writes the author's version.
  o.files.KeepMine(o.doc, {"A.xml"});
  out = o.files.Save(o.doc, false);
  EXPECT_TRUE(out.saved()) << out.problems.ToString();
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("A.xml")), 40);
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("B.xml")), 41);
}

TEST(AlphabetFilesTest, ReloadTakesTheDisksVersionAsOneUndoableStep) {
  Opened o;
  BendOnDisk(o.dir.File("B.xml"), 66);
  std::string manifest = ReadAll(o.dir.File("alphabet.json"));
  manifest.replace(manifest.find("Test fixture"), 12, "Renamed elsewhere");
  WriteAll(o.dir.File("alphabet.json"), manifest);
  std::vector<std::string> changed;
  for (const auto& e : o.files.ChangedOnDisk(o.doc)) {
    EXPECT_FALSE(e.edited_here) << e.file;
    changed.push_back(e.file);
  }
  ASSERT_EQ(changed.size(), 2u);
  FileStamps stamps;
  Result<Alphabet> disk = LoadAlphabet(o.dir.path(), &stamps);
  ASSERT_TRUE(disk.ok());
  const Document before = o.doc;
  o.history.Execute(o.doc, Composite(o.files.Reload(o.doc, changed, *disk.value, {}, stamps),
                                     "Reload from disk"));
  EXPECT_EQ(o.doc.FindLetter(o.Id("B"))->gesture.phases[0][static_cast<int>(Dof::kIndex1x)], 66);
  EXPECT_EQ(o.doc.alphabet().name, "Renamed elsewhere");
  EXPECT_TRUE(o.files.ChangedOnDisk(o.doc).empty());
  EXPECT_TRUE(o.files.Plan(o.doc).empty());
  EXPECT_EQ(o.history.size(), 1);
  ASSERT_TRUE(o.history.Undo(o.doc));
  EXPECT_EQ(o.doc, before);
}

TEST(AlphabetFilesTest, RenameCarriesTheReleasePairsAndTheFile) {
  Opened o;
  const ReleaseTable& t = o.doc.alphabet().release_table;
  ASSERT_TRUE(t.IsSkipped("A", "B"));
  const int pairs_of_a = static_cast<int>(
      std::count_if(t.skipped_pairs().begin(), t.skipped_pairs().end(),
                    [](const ReleaseTable::Pair& p) { return p.first == "A" || p.second == "A"; }));
  ASSERT_GT(pairs_of_a, 0);
  o.history.Execute(o.doc, RenameLetter(o.doc, o.Id("A"), "Q2", "Q2.xml"));
  EXPECT_TRUE(o.doc.alphabet().release_table.IsSkipped("Q2", "B"));
  EXPECT_FALSE(o.doc.alphabet().release_table.IsSkipped("A", "B"));
  const AlphabetFiles::Outcome out = o.files.Save(o.doc, false);
  ASSERT_TRUE(out.saved()) << out.problems.ToString();
  EXPECT_TRUE(Contains(out.written, "Q2.xml"));
  EXPECT_TRUE(Contains(out.written, "A.xml"));  // Removed.
  EXPECT_FALSE(Contains(testing::ListDir(o.dir.path()), "A.xml"));

  Result<Alphabet> reloaded = LoadAlphabet(o.dir.path());
  EXPECT_TRUE(reloaded.ok()) << reloaded.problems.ToString();
  EXPECT_EQ(reloaded.problems.WarningCount(), 0) << reloaded.problems.ToString();
  const ReleaseTable& r = reloaded.value->release_table;
  EXPECT_EQ(std::count_if(
                r.skipped_pairs().begin(), r.skipped_pairs().end(),
                [](const ReleaseTable::Pair& p) { return p.first == "Q2" || p.second == "Q2"; }),
            pairs_of_a);
  // Undo brings the name and the pairs back in one step.
  o.history.Undo(o.doc);
  EXPECT_TRUE(o.doc.alphabet().release_table.IsSkipped("A", "B"));
  EXPECT_EQ(o.doc.alphabet().FindLetter("Q2"), -1);
}

// A cell forced to each kind in turn: each one undo step, saved, read back
// as the same entry; renaming a letter takes its partial pairs along.
TEST(AlphabetFilesTest, ACellTakesEachKindAndKeepsItOnDisk) {
  Opened o;
  const ReleaseTable::Entry release{TransitionKind::kRelease, {}};
  const ReleaseTable::Entry direct{TransitionKind::kDirect, {}};
  const ReleaseTable::Entry partial{
      TransitionKind::kPartial,
      {ChainBit(Chain::kThumb) | ChainBit(Chain::kMiddle), 0.75f, 0.3f, Stagger::kEarly}};
  ASSERT_EQ(o.doc.alphabet().release_table.EntryOf("A", "C"), release);
  o.history.Execute(o.doc, SetReleaseEntry("A", "C", release, partial));
  EXPECT_EQ(o.doc.alphabet().release_table.EntryOf("A", "C"), partial);
  ASSERT_TRUE(o.files.Save(o.doc, false).saved());
  Result<Alphabet> back = LoadAlphabet(o.dir.path());
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_EQ(back.value->release_table.EntryOf("A", "C"), partial);
  o.history.Execute(o.doc, SetReleaseEntry("A", "C", partial, direct));
  EXPECT_EQ(o.doc.alphabet().release_table.EntryOf("A", "C"), direct);
  ASSERT_TRUE(o.history.Undo(o.doc));
  EXPECT_EQ(o.doc.alphabet().release_table.EntryOf("A", "C"), partial);
  o.history.Execute(o.doc, RenameLetter(o.doc, o.Id("A"), "Q2", "Q2.xml"));
  EXPECT_EQ(o.doc.alphabet().release_table.EntryOf("Q2", "C"), partial);
  ASSERT_TRUE(o.files.Save(o.doc, false).saved());
  back = LoadAlphabet(o.dir.path());
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_EQ(back.value->release_table.EntryOf("Q2", "C"), partial);
  ASSERT_TRUE(o.history.Undo(o.doc));
  ASSERT_TRUE(o.history.Undo(o.doc));
  EXPECT_EQ(o.doc.alphabet().release_table.EntryOf("A", "C"), release);
}

TEST(AlphabetFilesTest, AnUnreadableReleaseTableIsAnErrorAndIsNeverWrittenOver) {
  Opened o;
  // Larger than any release table may be: it exists but cannot be read.
  const std::string big =
      "<release-table>" + std::string(kMaxReleaseTableBytes, ' ') + "</release-table>";
  WriteAll(o.dir.File("release.xml"), big);
  FileStamps stamps;
  Result<Alphabet> loaded = LoadAlphabet(o.dir.path(), &stamps);
  ASSERT_TRUE(loaded.value.has_value());
  EXPECT_TRUE(loaded.problems.HasErrors()) << loaded.problems.ToString();
  EXPECT_TRUE(loaded.value->release_table_read_only);
  o.doc = Document(*loaded.value, o.dir.path());
  o.files = AlphabetFiles(o.doc, stamps);
  o.history.Execute(o.doc, SetReleaseSkip("A", "C", false, true));
  o.Bend("A", 12);
  const AlphabetFiles::Outcome out = o.files.Save(o.doc, false);
  EXPECT_TRUE(out.problems.HasErrors());
  EXPECT_EQ(ReadAll(o.dir.File("release.xml")), big);
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("A.xml")), 12);  // The rest is saved.
  // SaveAlphabet refuses it too.
  EXPECT_TRUE(SaveAlphabet(o.dir.path(), o.doc.alphabet()).HasErrors());
  EXPECT_EQ(ReadAll(o.dir.File("release.xml")), big);
}

TEST(AlphabetFilesTest, ALetterCannotTakeAnotherFilesRole) {
  Opened o;
  const Alphabet& a = o.doc.alphabet();
  EXPECT_NE(LetterProblem(a, "release", "release.xml"), "");
  EXPECT_NE(LetterProblem(a, "alphabet", "alphabet.json"), "");
  EXPECT_NE(LetterProblem(a, "Release", "Release.XML"), "");
  EXPECT_NE(LetterProblem(a, "X", "B.xml"), "");
  EXPECT_NE(LetterProblem(a, "a\nb", "ab.xml"), "");
  EXPECT_EQ(LetterProblem(a, "Q", "Q.xml"), "");
  // A document holding such a letter saves nothing at all.
  Letter bad = a.letters[0];
  bad.name = "release";
  bad.file = "release.xml";
  o.history.Execute(o.doc, AddLetter(0, bad));
  const std::string table = ReadAll(o.dir.File("release.xml"));
  const AlphabetFiles::Outcome out = o.files.Save(o.doc, false);
  EXPECT_TRUE(out.problems.HasErrors());
  EXPECT_TRUE(out.written.empty());
  EXPECT_EQ(ReadAll(o.dir.File("release.xml")), table);
}

TEST(AlphabetFilesTest, SavingKeepsModeOwnerAndLinksAndRefusesReadOnlyFiles) {
  Opened o;
  ASSERT_EQ(chmod(o.dir.File("A.xml").c_str(), 0600), 0);
  const bool root = geteuid() == 0;
  if (root) ASSERT_EQ(chown(o.dir.File("A.xml").c_str(), 1000, 1000), 0);
  ASSERT_EQ(chmod(o.dir.File("B.xml").c_str(), 0444), 0);
  // C.xml is a link to a file in a subfolder; E.xml to one outside.
  ASSERT_EQ(mkdir(o.dir.File("sub").c_str(), 0755), 0);
  ASSERT_EQ(rename(o.dir.File("C.xml").c_str(), o.dir.File("sub/C.xml").c_str()), 0);
  ASSERT_EQ(symlink("sub/C.xml", o.dir.File("C.xml").c_str()), 0);
  TempDir outside;
  ASSERT_EQ(rename(o.dir.File("E.xml").c_str(), outside.File("E.xml").c_str()), 0);
  ASSERT_EQ(symlink(outside.File("E.xml").c_str(), o.dir.File("E.xml").c_str()), 0);
  o.Load();
  for (const char* name : {"A", "B", "C", "E"}) o.Bend(name, 33);
  Letter q = o.doc.alphabet().letters[0];
  q.name = "Q";
  q.file = "Q.xml";
  o.history.Execute(o.doc, AddLetter(0, q));
  const AlphabetFiles::Outcome out = o.files.Save(o.doc, false);

  struct stat st;
  ASSERT_EQ(stat(o.dir.File("A.xml").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  if (root) EXPECT_EQ(st.st_uid, 1000u);
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("A.xml")), 33);

  EXPECT_NE(out.problems.ToString().find("B.xml: error: not written: the file is read-only"),
            std::string::npos)
      << out.problems.ToString();
  EXPECT_NE(IndexFlexionOnDisk(o.dir.File("B.xml")), 33);

  ASSERT_EQ(lstat(o.dir.File("C.xml").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(IndexFlexionOnDisk(o.dir.File("sub/C.xml")), 33);

  EXPECT_NE(out.problems.ToString().find("E.xml: error: not written: a link to a file outside"),
            std::string::npos)
      << out.problems.ToString();
  EXPECT_NE(IndexFlexionOnDisk(outside.File("E.xml")), 33);
  // A letter that failed keeps the manifest as it was: it lists no Q.
  EXPECT_FALSE(Contains(out.written, "alphabet.json"));
  EXPECT_EQ(ReadAll(o.dir.File("alphabet.json")).find("\"Q\""), std::string::npos);
}

TEST(TextDiffTest, ListsTheChangedLinesOnly) {
  EXPECT_EQ(LineDiff("a\nb\nc\n", "a\nb\nc\n"), "");
  EXPECT_EQ(LineDiff("a\nb\nc\n", "a\nB\nc\nd\n"), "@@ line 2\n+ B\n- b\n@@ line 4\n+ d\n");
  EXPECT_NE(LineDiff(std::string(20, '\n'), "", 10).find("too long"), std::string::npos);
}

}  // namespace
}  // namespace dactyl::editor
