// SPDX-License-Identifier: MIT
#include "dactyl/alphabet_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "dactyl/gesture_io.h"
#include "test_util.h"

namespace dactyl {
namespace {

using testing::TempDir;

void CopyFixtureTo(const TempDir& dir) {
  const std::string command =
      "cp -r '" + testing::FixtureDir() + "/.' '" + dir.path() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
}

TEST(AlphabetIoTest, LoadsTheFixture) {
  const Result<Alphabet> r = LoadAlphabet(testing::FixtureDir());
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_TRUE(r.problems.empty()) << r.problems.ToString();
  const Alphabet& a = *r.value;
  EXPECT_EQ(a.name, "Test fixture");
  EXPECT_EQ(a.language, "en");
  EXPECT_EQ(a.handedness, Handedness::kRight);
  ASSERT_EQ(a.letters.size(), 10u);
  EXPECT_EQ(a.letters[0].name, "A");
  EXPECT_EQ(a.letters[3].name, "CH");
  EXPECT_EQ(a.letters[9].name, "Š");
  EXPECT_EQ(a.letters[9].file, "Š.xml");
  for (const Letter& l : a.letters) EXPECT_TRUE(l.loaded) << l.name;
  EXPECT_TRUE(a.release_table.IsSkipped("A", "B"));
  EXPECT_FALSE(a.release_table.IsSkipped("B", "C"));
  EXPECT_FLOAT_EQ(a.timing.hold, 0.14f);
  EXPECT_FLOAT_EQ(a.timing.rotation_speed, 400);
}

TEST(AlphabetIoTest, OneBadLetterDoesNotStopTheOthers) {
  const Result<Alphabet> r = LoadAlphabet(testing::TestData("broken_alphabet"));
  ASSERT_TRUE(r.value.has_value());
  EXPECT_FALSE(r.ok());
  const Alphabet& a = *r.value;
  ASSERT_EQ(a.letters.size(), 3u);
  EXPECT_TRUE(a.letters[0].loaded);
  EXPECT_FALSE(a.letters[1].loaded);
  EXPECT_TRUE(a.letters[2].loaded);
  const std::string all = r.problems.ToString();
  EXPECT_NE(all.find("broken_alphabet/B.xml:26: error: phase 2: missing <wrist_x>"),
            std::string::npos) << all;
  EXPECT_NE(all.find("broken_alphabet/release.xml:4: warning: unknown letter 'Q'"),
            std::string::npos) << all;
}

TEST(AlphabetIoTest, MissingFolderAndMissingLetterFileAreReported) {
  EXPECT_FALSE(LoadAlphabet("/nonexistent/alphabet").value.has_value());
  TempDir dir;
  CopyFixtureTo(dir);
  ASSERT_EQ(std::remove(dir.File("O.xml").c_str()), 0);
  ASSERT_EQ(std::remove(dir.File("release.xml").c_str()), 0);
  const Result<Alphabet> r = LoadAlphabet(dir.path());
  ASSERT_TRUE(r.value.has_value());
  EXPECT_EQ(r.problems.ErrorCount(), 1) << r.problems.ToString();
  EXPECT_NE(r.problems.ToString().find(
                dir.File("O.xml") + ": error: cannot open: No such file"),
            std::string::npos);
  EXPECT_NE(r.problems.ToString().find("no release table: every release is played"),
            std::string::npos);
  EXPECT_EQ(r.value->release_table.SkipCount(), 0);
}

TEST(AlphabetIoTest, SaveThenLoadGivesTheSameAlphabet) {
  const Alphabet original = testing::LoadFixture();
  TempDir dir;
  SaveReport report;
  ASSERT_FALSE(SaveAlphabet(dir.path(), original, &report).HasErrors());
  EXPECT_EQ(report.files_written, 12);  // Manifest, 10 letters, the table.
  const Result<Alphabet> back = LoadAlphabet(dir.path());
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_EQ(back.value->name, original.name);
  EXPECT_EQ(back.value->timing, original.timing);
  EXPECT_EQ(back.value->release_table, original.release_table);
  ASSERT_EQ(back.value->letters.size(), original.letters.size());
  for (size_t i = 0; i < original.letters.size(); ++i) {
    EXPECT_EQ(back.value->letters[i].name, original.letters[i].name);
    EXPECT_EQ(back.value->letters[i].gesture, original.letters[i].gesture);
  }
  // Saving again writes nothing.
  ASSERT_FALSE(SaveAlphabet(dir.path(), *back.value, &report).HasErrors());
  EXPECT_EQ(report.files_written, 0);
  EXPECT_EQ(report.files_unchanged, 12);
}

TEST(AlphabetIoTest, SavingOneChangedLetterRewritesOnlyItsFile) {
  TempDir dir;
  CopyFixtureTo(dir);
  Alphabet a = *LoadAlphabet(dir.path()).value;
  SaveReport report;
  ASSERT_FALSE(SaveAlphabet(dir.path(), a, &report).HasErrors());
  struct stat before;
  ASSERT_EQ(stat(dir.File("B.xml").c_str(), &before), 0);
  a.letters[0].gesture.phases[0][Dof::kWristX] = 12.5f;
  ASSERT_FALSE(SaveAlphabet(dir.path(), a, &report).HasErrors());
  EXPECT_EQ(report.files_written, 1);
  struct stat after;
  ASSERT_EQ(stat(dir.File("B.xml").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_EQ(LoadGesture(dir.File("A.xml")).value->phases[0][Dof::kWristX], 12.5f);
}

TEST(AlphabetIoTest, ManifestRoundTripsTimingAndOrder) {
  Alphabet a;
  a.name = "Česká prstová abeceda";
  a.language = "cs";
  a.handedness = Handedness::kLeft;
  a.timing.hold = 0.2f;
  a.timing.dof_speeds[static_cast<int>(Dof::kWristX)] = 150;
  a.letters.push_back({"Z", "Z.xml", {}, false});
  a.letters.push_back({"CH", "CH.xml", {}, false});
  const std::string text = FormatManifest(a);
  EXPECT_NE(text.find("\"hold\": 0.2,"), std::string::npos) << text;
  const Result<Alphabet> back = ParseManifest(text, "alphabet.json");
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_EQ(back.value->name, a.name);
  EXPECT_EQ(back.value->handedness, Handedness::kLeft);
  EXPECT_EQ(back.value->timing, a.timing);
  ASSERT_EQ(back.value->letters.size(), 2u);
  EXPECT_EQ(back.value->letters[0].name, "Z");
  EXPECT_EQ(back.value->letters[1].name, "CH");
  EXPECT_EQ(FormatManifest(*back.value), text);
}

TEST(AlphabetIoTest, TheFixtureManifestIsWrittenBackByteForByte) {
  // Whole numbers stay whole ("400", not "400.0"): load -> save changes
  // nothing.
  EXPECT_EQ(FormatManifest(testing::LoadFixture()),
            testing::ReadAll(testing::FixtureDir() + "/alphabet.json"));
}

TEST(AlphabetIoTest, ReleaseTableNamesLettersCaseInsensitively) {
  TempDir dir;
  CopyFixtureTo(dir);
  testing::WriteAll(dir.File("release.xml"),
                    "<release-table><skip from='a' to='š'/>"
                    "<skip from='ch' to='O'/></release-table>");
  const Result<Alphabet> r = LoadAlphabet(dir.path());
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_TRUE(r.problems.empty()) << r.problems.ToString();
  EXPECT_TRUE(r.value->release_table.IsSkipped("A", "Š"));
  EXPECT_TRUE(r.value->release_table.IsSkipped("CH", "O"));
}

TEST(AlphabetIoTest, UnknownKeysAreWarnings) {
  const Result<Alphabet> r = ParseManifest(
      "{\"format\": \"dactyl-alphabet\", \"version\": 1, \"name\": \"x\",\n"
      "\"colour\": \"red\", \"letters\": []}",
      "m.json");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].ToString(), "m.json:2: warning: unknown key 'colour' ignored");
}

TEST(AlphabetIoTest, ValidateFindsIdenticalGestures) {
  Alphabet a = testing::LoadFixture();
  a.letters[1].gesture = a.letters[0].gesture;
  const Problems p = ValidateAlphabet(a, "fx");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].ToString(), "fx/B.xml: warning: gesture of 'B' is identical to 'A'");
}

TEST(AlphabetIoTest, SafeFileNames) {
  EXPECT_TRUE(IsSafeFileName("A.xml"));
  EXPECT_TRUE(IsSafeFileName("Č.xml"));
  EXPECT_FALSE(IsSafeFileName("../A.xml"));
  EXPECT_FALSE(IsSafeFileName("sub/A.xml"));
  EXPECT_FALSE(IsSafeFileName(".."));
  EXPECT_FALSE(IsSafeFileName(""));
  EXPECT_FALSE(IsSafeFileName("/etc/passwd"));
}

}  // namespace
}  // namespace dactyl
