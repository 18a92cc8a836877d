// SPDX-License-Identifier: MIT
#include "dactyl/io/gesture_io.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <random>

#include "dactyl/io/platform.h"
#include "test_util.h"

namespace dactyl {
namespace {

using testing::TempDir;

Gesture RandomGesture(std::mt19937& rng, int phases) {
  Gesture g;
  for (int k = 0; k < phases; ++k) {
    Phase p;
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      p[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
    }
    g.phases.push_back(p);
  }
  return g;
}

int XmlLint(const std::string& dtd, const std::string& file) {
  const std::string command =
      std::string(DACTYL_XMLLINT) + " --noout --dtdvalid '" + dtd + "' '" + file + "' 2>/dev/null";
  return std::system(command.c_str());
}

TEST(GestureIoTest, ReadsTheFixtureLetters) {
  const Result<Gesture> a = LoadGesture(testing::TestData("fixture/A.xml"));
  ASSERT_TRUE(a.ok()) << a.problems.ToString();
  ASSERT_EQ(a.value->phases.size(), 2u);
  EXPECT_EQ(a.value->Hold()[Dof::kIndex1x], 90);
  EXPECT_EQ(a.value->Release()[Dof::kIndex1x], 40);
  const Result<Gesture> j = LoadGesture(testing::TestData("fixture/J.xml"));
  ASSERT_TRUE(j.ok());
  EXPECT_EQ(j.value->phases.size(), 5u);
  EXPECT_EQ(j.value->HoldIndex(), 3);
}

TEST(GestureIoTest, AcceptsWhiteSpaceCommentsAndSignsAroundNumbers) {
  std::string xml = "<?xml version=\"1.0\"?>\n<!-- a note -->\n<gesture>\n";
  for (int k = 0; k < 2; ++k) {
    xml += "<phase>";
    for (int d = 0; d < kDofCount; ++d) {
      const std::string n(GetDofInfo(d).name);
      xml += "<" + n + "> +1.5e0 </" + n + "><!-- c -->";
    }
    xml += "</phase>\n";
  }
  xml += "</gesture>";
  const Result<Gesture> g = ParseGesture(xml, "inline.xml");
  ASSERT_TRUE(g.ok()) << g.problems.ToString();
  EXPECT_EQ(g.value->phases[1][Dof::kPinky2x], 1.5f);
}

TEST(GestureIoTest, LoadSaveLoadIsIdentical) {
  std::mt19937 rng(11);
  TempDir dir;
  for (int trial = 0; trial < 200; ++trial) {
    const Gesture original = RandomGesture(rng, 2 + trial % 5);
    const std::string path = dir.File("g.xml");
    ASSERT_FALSE(SaveGesture(path, original).HasErrors());
    const Result<Gesture> loaded = LoadGesture(path);
    ASSERT_TRUE(loaded.ok()) << loaded.problems.ToString();
    ASSERT_EQ(*loaded.value, original) << "trial " << trial;
    EXPECT_EQ(FormatGesture(*loaded.value), testing::ReadAll(path));
  }
}

TEST(GestureIoTest, WritesShortNumbers) {
  Gesture g;
  g.phases.resize(2);
  g.phases[0][Dof::kIndex1x] = 0.1f;
  g.phases[0][Dof::kHandTx] = -0.0f;
  const std::string text = FormatGesture(g);
  EXPECT_NE(text.find("<index_1x>0.1</index_1x>"), std::string::npos);
  EXPECT_NE(text.find("<hand_tx>0</hand_tx>"), std::string::npos);
  EXPECT_EQ(text.find("-0"), std::string::npos);
}

TEST(GestureIoTest, EveryWrittenFileValidatesAgainstTheDtd) {
  std::mt19937 rng(5);
  TempDir dir;
  const std::string dtd = testing::SourcePath("alphabets/gesture.dtd");
  for (int phases : {2, 3, 7}) {
    const std::string path = dir.File("g" + std::to_string(phases) + ".xml");
    ASSERT_FALSE(SaveGesture(path, RandomGesture(rng, phases)).HasErrors());
    EXPECT_EQ(XmlLint(dtd, path), 0) << testing::ReadAll(path);
  }
}

TEST(GestureIoTest, TheDtdRejectsAGestureWithOnePhase) {
  // The validation above can fail: xmllint enforces (phase, phase+).
  TempDir dir;
  const std::string path = dir.File("one.xml");
  Gesture g;
  g.phases.resize(1);
  testing::WriteAll(path, FormatGesture(g));
  EXPECT_NE(XmlLint(testing::SourcePath("alphabets/gesture.dtd"), path), 0);
}

TEST(GestureIoTest, UnchangedFilesAreNotRewritten) {
  TempDir dir;
  const std::string path = dir.File("A.xml");
  Gesture g;
  g.phases.resize(2);
  bool written = false;
  ASSERT_FALSE(SaveGesture(path, g, &written).HasErrors());
  EXPECT_TRUE(written);
  const PathInfo before = StatPath(path);
  ASSERT_TRUE(before.exists);
  ASSERT_FALSE(SaveGesture(path, g, &written).HasErrors());
  EXPECT_FALSE(written);
  const PathInfo after = StatPath(path);
  ASSERT_TRUE(after.exists);
  EXPECT_EQ(before.inode, after.inode);
  EXPECT_EQ(before.mtime_ns, after.mtime_ns);
  g.phases[0][Dof::kWristX] = 10;
  ASSERT_FALSE(SaveGesture(path, g, &written).HasErrors());
  EXPECT_TRUE(written);
}

TEST(GestureIoTest, SavingLeavesNoTemporaryFiles) {
  TempDir dir;
  Gesture g;
  g.phases.resize(3);
  ASSERT_FALSE(SaveGesture(dir.File("B.xml"), g).HasErrors());
  int entries = 0;
  DIR* d = opendir(dir.path().c_str());
  while (dirent* e = readdir(d)) entries += e->d_name[0] != '.';
  closedir(d);
  EXPECT_EQ(entries, 1);
}

TEST(GestureIoTest, SavingIntoAMissingFolderIsAnErrorNotACrash) {
  Gesture g;
  g.phases.resize(2);
  const Problems p = SaveGesture("/nonexistent-dactyl/dir/A.xml", g);
  ASSERT_TRUE(p.HasErrors());
  EXPECT_NE(p[0].ToString().find("/nonexistent-dactyl/dir/A.xml: error: cannot write"),
            std::string::npos)
      << p.ToString();
}

TEST(GestureIoTest, CollectsEveryProblemOfAFile) {
  std::string xml = "<gesture>\n<phase>";
  for (int d = 0; d < kDofCount; ++d) {
    const std::string n(GetDofInfo(d).name);
    xml += "<" + n + ">" + (d == 3 ? "x" : d == 10 ? "999" : "0") + "</" + n + ">";
  }
  xml += "</phase>\n</gesture>\n";
  const Result<Gesture> g = ParseGesture(xml, "many.xml");
  EXPECT_FALSE(g.value.has_value());
  ASSERT_EQ(g.problems.ErrorCount(), 3) << g.problems.ToString();
  EXPECT_EQ(g.problems[0].message, "phase 1: <wrist_z>: not a number: 'x'");
  EXPECT_EQ(g.problems[1].message,
            "phase 1: value 999 out of range for index_1x (-30..100); read as 100");
  EXPECT_EQ(g.problems[2].message,
            "a gesture needs at least 2 phases (a hold and a release), found 1");
}

TEST(GestureIoTest, MissingFileNamesThePath) {
  const Result<Gesture> g = LoadGesture("/nonexistent/Q.xml");
  ASSERT_EQ(g.problems.size(), 1u);
  EXPECT_EQ(g.problems[0].ToString(),
            "/nonexistent/Q.xml: error: cannot open: No such file or directory");
}

}  // namespace
}  // namespace dactyl

namespace dactyl {
namespace {

// Hostile gesture files: each gives a clear message and bounded work.
std::string PhaseXml() {
  std::string p = "<phase>";
  for (int d = 0; d < kDofCount; ++d) {
    const std::string name(GetDofInfo(d).name);
    p += "<" + name + ">0</" + name + ">";
  }
  return p + "</phase>\n";
}

TEST(HostileGestureTest, TooManyPhasesAreRefusedAtTheFirstOneTooMany) {
  std::string xml = "<?xml version=\"1.0\"?>\n<gesture>\n";
  for (int i = 0; i < kMaxPhasesPerGesture + 5; ++i) xml += PhaseXml();
  xml += "</gesture>\n";
  const Result<Gesture> r = ParseGesture(xml, "many.xml");
  EXPECT_FALSE(r.value);
  ASSERT_FALSE(r.problems.empty());
  EXPECT_EQ(r.problems[0].ToString(),
            "many.xml:" + std::to_string(kMaxPhasesPerGesture + 3) +
                ": error: too many phases: a gesture may have at most 1000");
}

TEST(HostileGestureTest, AHugeFileIsRefusedBeforeItIsParsed) {
  const testing::TempDir dir;
  std::string xml = "<?xml version=\"1.0\"?>\n<gesture>\n";
  while (xml.size() <= kMaxGestureFileBytes) xml += PhaseXml();
  xml += "</gesture>\n";
  testing::WriteAll(dir.File("huge.xml"), xml);
  const Result<Gesture> r = LoadGesture(dir.File("huge.xml"));
  EXPECT_FALSE(r.value);
  ASSERT_FALSE(r.problems.empty());
  EXPECT_EQ(r.problems[0].ToString(), dir.File("huge.xml") + ": error: file too large (" +
                                          std::to_string(xml.size()) + " bytes; the limit is " +
                                          std::to_string(kMaxGestureFileBytes) + ")");
}

TEST(HostileGestureTest, DeeplyNestedXmlIsAnErrorNotARecursion) {
  std::string xml = "<?xml version=\"1.0\"?>\n<gesture>";
  for (int i = 0; i < 100000; ++i) xml += "<phase>";
  for (int i = 0; i < 100000; ++i) xml += "</phase>";
  xml += "</gesture>\n";
  const Result<Gesture> r = ParseGesture(xml, "deep.xml");
  EXPECT_FALSE(r.value);
  ASSERT_FALSE(r.problems.empty());
  EXPECT_EQ(r.problems[0].ToString(),
            "deep.xml:2: error: not well-formed XML: elements nested too deeply");
}

TEST(GestureIoTest, AValuePastItsLimitIsAnErrorButTheLetterStillLoads) {
  std::string xml = "<gesture>";
  for (int phase = 0; phase < 2; ++phase) {
    xml += "<phase>";
    for (int d = 0; d < kDofCount; ++d) {
      const std::string n(GetDofInfo(d).name);
      const char* v = phase == 0 && d == static_cast<int>(Dof::kIndex2x)   ? "500"
                      : phase == 1 && d == static_cast<int>(Dof::kIndex1x) ? "-1e300"
                                                                           : "0";
      xml += "<" + n + ">" + v + "</" + n + ">";
    }
    xml += "</phase>";
  }
  xml += "</gesture>";
  const Result<Gesture> r = ParseGesture(xml, "B.xml");
  EXPECT_EQ(r.problems.ErrorCount(), 2) << r.problems.ToString();
  ASSERT_TRUE(r.value.has_value());
  const DofInfo& pip = GetDofInfo(static_cast<int>(Dof::kIndex2x));
  EXPECT_EQ(r.value->phases[0][static_cast<int>(Dof::kIndex2x)], pip.max);
  EXPECT_EQ(r.value->phases[1][static_cast<int>(Dof::kIndex1x)],
            GetDofInfo(static_cast<int>(Dof::kIndex1x)).min);
  // Any other error still gives no gesture.
  std::string broken = xml;
  broken.replace(broken.find("<wrist_x>0</wrist_x>"), 20, "");
  EXPECT_FALSE(ParseGesture(broken, "B.xml").value.has_value());
}

}  // namespace
}  // namespace dactyl
