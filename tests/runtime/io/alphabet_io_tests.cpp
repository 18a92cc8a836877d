// SPDX-License-Identifier: MIT
#include "dactyl/io/alphabet_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "dactyl/io/gesture_io.h"
#include "test_util.h"

namespace dactyl {
namespace {

using testing::TempDir;

void CopyFixtureTo(const TempDir& dir) {
  ASSERT_TRUE(testing::CopyFolderContents(testing::FixtureDir(), dir.path()));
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
            std::string::npos)
      << all;
  EXPECT_NE(all.find("broken_alphabet/release.xml:4: warning: unknown letter 'Q'"),
            std::string::npos)
      << all;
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
  EXPECT_NE(r.problems.ToString().find(dir.File("O.xml") + ": error: cannot open: No such file"),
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

// A copy of the fixture in a temporary folder.
struct FixtureCopy {
  testing::TempDir dir;
  FixtureCopy() { testing::CopyFolderContents(testing::FixtureDir(), dir.path()); }
};

// Windows has neither FIFOs nor alarm(): not built there.
#ifndef _WIN32
TEST(AlphabetIoTest, AFifoNeverHangsTheLoader) {
  FixtureCopy copy;
  ASSERT_EQ(unlink(copy.dir.File("B.xml").c_str()), 0);
  ASSERT_EQ(mkfifo(copy.dir.File("B.xml").c_str(), 0644), 0);
  ASSERT_EQ(unlink(copy.dir.File("release.xml").c_str()), 0);
  ASSERT_EQ(mkfifo(copy.dir.File("release.xml").c_str(), 0644), 0);
  alarm(20);  // A reader waiting for a writer would wait forever: fail instead.
  const Result<Alphabet> r = LoadAlphabet(copy.dir.path());
  alarm(0);
  ASSERT_TRUE(r.value.has_value());
  const std::string text = r.problems.ToString();
  EXPECT_NE(text.find("B.xml: error: not a regular file"), std::string::npos) << text;
  EXPECT_NE(text.find("release.xml: error: release table: not a regular file"), std::string::npos)
      << text;
  EXPECT_TRUE(r.value->release_table_read_only);
}
#endif

TEST(AlphabetIoTest, AMissingTableIsAWarningAndAnUnreadableOneAnError) {
  FixtureCopy copy;
  ASSERT_EQ(unlink(copy.dir.File("release.xml").c_str()), 0);
  Result<Alphabet> r = LoadAlphabet(copy.dir.path());
  EXPECT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_FALSE(r.value->release_table_read_only);
  ASSERT_TRUE(std::filesystem::create_directory(copy.dir.File("release.xml")));
  r = LoadAlphabet(copy.dir.path());
  EXPECT_TRUE(r.problems.HasErrors());
  EXPECT_TRUE(r.value->release_table_read_only);
}

TEST(AlphabetIoTest, ATableWritesNothingOverTheManifest) {
  FixtureCopy copy;
  const std::string manifest = testing::ReadAll(copy.dir.File("alphabet.json"));
  std::string changed = manifest;
  changed.replace(changed.find("\"release.xml\""), 13, "\"alphabet.json\"");
  testing::WriteAll(copy.dir.File("alphabet.json"), changed);
  const Result<Alphabet> r = LoadAlphabet(copy.dir.path());
  ASSERT_TRUE(r.value.has_value());
  EXPECT_TRUE(r.value->release_table_read_only);
  EXPECT_TRUE(SaveAlphabetReleaseTable(copy.dir.path(), *r.value).HasErrors());
  EXPECT_TRUE(SaveAlphabet(copy.dir.path(), *r.value).HasErrors());
  EXPECT_EQ(testing::ReadAll(copy.dir.File("alphabet.json")), changed);
}

TEST(AlphabetIoTest, ManyTableProblemsAreSummedUpAfterAHundred) {
  FixtureCopy copy;
  std::string table = "<release-table>\n";
  for (int i = 0; i < 250; ++i) {
    table += "  <skip from=\"X" + std::to_string(i) + "\" to=\"A\"/>\n";
  }
  table += "</release-table>\n";
  testing::WriteAll(copy.dir.File("release.xml"), table);
  const Result<Alphabet> r = LoadAlphabet(copy.dir.path());
  ASSERT_EQ(r.problems.size(), kMaxProblemsPerFile + 1) << r.problems.ToString();
  EXPECT_EQ(r.problems[kMaxProblemsPerFile].ToString(),
            copy.dir.File("release.xml") +
                ": warning: ... and 150 more problems in this file, not shown");
}

TEST(AlphabetIoTest, AManifestLargerThanAMegabyteIsRefused) {
  FixtureCopy copy;
  std::string manifest = testing::ReadAll(copy.dir.File("alphabet.json"));
  manifest.insert(manifest.rfind('}'), ",\"pad\": \"" + std::string(kMaxManifestBytes, 'x') + "\"");
  testing::WriteAll(copy.dir.File("alphabet.json"), manifest);
  const Result<Alphabet> r = LoadAlphabet(copy.dir.path());
  EXPECT_FALSE(r.value.has_value());
  EXPECT_NE(r.problems.ToString().find("file too large"), std::string::npos);
}

TEST(AlphabetIoTest, TheLinesOfTenThousandLettersAreRight) {
  std::string json =
      "{\"format\": \"dactyl-alphabet\", \"version\": 1, \"name\": \"x\",\n"
      "\"letters\": [\n";
  for (int i = 0; i < 10000; ++i) {
    json += std::string(i ? "," : "") + "{\"letter\": \"L" + std::to_string(i) + "\"}\n";
  }
  json += ",{\"letter\": \"L1\"}]}\n";
  const Result<Alphabet> r = ParseManifest(json, "m.json");
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].ToString(),
            "m.json:10003: error: letter 'L1' is listed twice (also line 4; letters match "
            "case-insensitively)");
}

TEST(AlphabetIoTest, FileRolesNameEveryLetterInvolved) {
  Alphabet a = testing::LoadFixture();
  EXPECT_TRUE(CheckFileRoles(a, "fx").empty());
  a.letters[1].file = "a.XML";  // A's file, on Windows and macOS.
  a.letters[2].file = "release.xml";
  const Problems p = CheckFileRoles(a, "fx");
  ASSERT_EQ(p.ErrorCount(), 3) << p.ToString();  // A and B share one; C is the table's.
  EXPECT_NE(p.ToString().find("'C': file 'release.xml' is the release table's file"),
            std::string::npos);
}

TEST(AlphabetIoTest, NamesWindowsCannotHoldAndControlCharacters) {
  for (const char* bad : {"CON", "con.xml", "NUL.xml", "com1.xml", "LPT9", "A.", "A ", "a:b"}) {
    EXPECT_TRUE(IsReservedOnWindows(bad)) << bad;
  }
  for (const char* good : {"A.xml", "CONX.xml", "Č.xml", "com0.xml", "console.xml"}) {
    EXPECT_FALSE(IsReservedOnWindows(good)) << good;
  }
  EXPECT_TRUE(HasControlCharacter("a\nb"));
  EXPECT_TRUE(HasControlCharacter("\x1b[2K"));
  EXPECT_TRUE(HasControlCharacter("a\xc2\x85"));  // U+0085, next line.
  EXPECT_FALSE(HasControlCharacter("Šß"));
}

}  // namespace
}  // namespace dactyl
