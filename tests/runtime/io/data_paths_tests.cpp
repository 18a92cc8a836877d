// SPDX-License-Identifier: MIT
#include "dactyl/io/data_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "dactyl/io/platform.h"
#include "test_util.h"

namespace dactyl {
namespace {

TEST(DataPathsTest, ExplicitFolderWins) { EXPECT_EQ(FindDataDir("/some/where"), "/some/where"); }

TEST(DataPathsTest, EnvironmentComesNext) {
  testing::SetEnvironment("DACTYL_DATA", "/from/env");
  EXPECT_EQ(FindDataDir(), "/from/env");
  testing::SetEnvironment("DACTYL_DATA", nullptr);
}

TEST(DataPathsTest, BuildTreeFindsTheSourceData) {
  // The test binary is not installed: the source tree it was built from
  // holds alphabets/ and assets/.
  testing::SetEnvironment("DACTYL_DATA", nullptr);
  const std::string dir = FindDataDir();
  ASSERT_FALSE(dir.empty());
  EXPECT_TRUE(StatPath(DefaultHandModelPath(dir)).exists) << dir;
}

TEST(DataPathsTest, AlphabetByPathOrByBundledName) {
  testing::TempDir data;
  ASSERT_TRUE(MakeFolder(data.File("alphabets")));
  ASSERT_TRUE(MakeFolder(data.File("alphabets/demo")));
  testing::WriteAll(data.File("alphabets/demo/alphabet.json"), "{}");
  EXPECT_EQ(ResolveAlphabetDir("demo", data.path()), data.File("alphabets/demo"));
  EXPECT_EQ(ResolveAlphabetDir(data.File("alphabets/demo"), "/elsewhere"),
            data.File("alphabets/demo"));
  // Unknown names come back unchanged for the loader to report.
  EXPECT_EQ(ResolveAlphabetDir("missing", data.path()), "missing");
  // A name never climbs out of the data folder.
  EXPECT_EQ(ResolveAlphabetDir("../alphabets/demo", data.path()), "../alphabets/demo");
}

TEST(DataPathsTest, AnExistingFolderIsNeverSwappedForTheBundledAlphabet) {
  testing::TempDir data, work;
  ASSERT_TRUE(MakeFolder(data.File("alphabets")));
  ASSERT_TRUE(MakeFolder(data.File("alphabets/demo")));
  testing::WriteAll(data.File("alphabets/demo/alphabet.json"), "{}");
  // Beside the program's working folder: a demo/ without a manifest and a
  // file named like the alphabet.
  ASSERT_TRUE(MakeFolder(work.File("demo")));
  testing::WriteAll(work.File("notes"), "");
  char cwd[4096];
  ASSERT_NE(getcwd(cwd, sizeof cwd), nullptr);
  ASSERT_EQ(chdir(work.path().c_str()), 0);
  // The folder itself, for the loader to report its missing manifest (and
  // so for --write never to reach the bundled alphabet).
  EXPECT_EQ(ResolveAlphabetDir("demo", data.path()), "demo");
  EXPECT_EQ(ResolveAlphabetDir("notes", data.path()), "notes");
  ASSERT_EQ(chdir(cwd), 0);
  // Elsewhere the same name is the bundled alphabet.
  EXPECT_EQ(ResolveAlphabetDir("demo", data.path()), data.File("alphabets/demo"));
}

}  // namespace
}  // namespace dactyl
