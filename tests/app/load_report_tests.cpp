// SPDX-License-Identifier: MIT
#include "dactyl/app/load_report.h"

#include <gtest/gtest.h>

#include <string>

#include "test_util.h"

namespace dactyl::app {
namespace {

using testing::TempDir;
using testing::TestData;

// The one policy: errors and warnings are printed, and the program goes on
// with the letters that loaded (the CLI's commands used to print errors
// only; render and the player printed both).
TEST(LoadReportTest, ABrokenLetterIsReportedAndTheOthersAreKept) {
  ::testing::internal::CaptureStderr();
  const std::optional<Alphabet> a = LoadAlphabetOrReport(TestData("broken_alphabet"));
  const std::string printed = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->letters.size(), 3u);
  EXPECT_FALSE(a->letters[a->FindLetter("B")].loaded);
  EXPECT_NE(printed.find("B.xml:"), std::string::npos) << printed;
  EXPECT_NE(printed.find(": error: phase 2: missing <wrist_x>"), std::string::npos) << printed;
}

TEST(LoadReportTest, WarningsArePrintedToo) {
  TempDir dir;
  std::string manifest = testing::ReadAll(TestData("fixture/alphabet.json"));
  manifest.insert(manifest.find('{') + 1, "\n  \"colour\": \"blue\",");
  for (const char* f : {"A.xml", "B.xml", "C.xml", "CH.xml", "E.xml", "H.xml", "J.xml", "L.xml",
                        "O.xml", "release.xml", "Š.xml"}) {
    testing::WriteAll(dir.File(f), testing::ReadAll(TestData(std::string("fixture/") + f)));
  }
  testing::WriteAll(dir.File("alphabet.json"), manifest);
  ::testing::internal::CaptureStderr();
  const std::optional<Alphabet> a = LoadAlphabetOrReport(dir.path());
  const std::string printed = ::testing::internal::GetCapturedStderr();
  ASSERT_TRUE(a.has_value());
  EXPECT_NE(printed.find(dir.File("alphabet.json") + ":2: warning:"), std::string::npos) << printed;
  EXPECT_NE(printed.find("colour"), std::string::npos) << printed;
}

TEST(LoadReportTest, AFolderWithoutAManifestStopsTheProgram) {
  TempDir dir;
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(LoadAlphabetOrReport(dir.path()).has_value());
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("alphabet.json"), std::string::npos) << printed;
}

// A file of a thousand problems prints a hundred and a count, not a
// thousand lines.
TEST(LoadReportTest, AtMostAHundredProblemsThenACount) {
  Problems many;
  for (int i = 1; i <= 1000; ++i) many.AddWarning("x.xml", i, "bad");
  ::testing::internal::CaptureStderr();
  EXPECT_TRUE(ReportProblems(many));  // Warnings only.
  const std::string printed = ::testing::internal::GetCapturedStderr();
  int lines = 0;
  for (char c : printed) lines += c == '\n';
  EXPECT_EQ(lines, 101);
  EXPECT_NE(printed.find("900 more"), std::string::npos) << printed;
  many.AddError("x.xml", 1001, "worse");
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(ReportProblems(many));
  ::testing::internal::GetCapturedStderr();
}

}  // namespace
}  // namespace dactyl::app
