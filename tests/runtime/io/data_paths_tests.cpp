// SPDX-License-Identifier: MIT
#include "dactyl/io/data_paths.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_util.h"

namespace dactyl {
namespace {

TEST(DataPathsTest, ExplicitFolderWins) { EXPECT_EQ(FindDataDir("/some/where"), "/some/where"); }

TEST(DataPathsTest, EnvironmentComesNext) {
  setenv("DACTYL_DATA", "/from/env", 1);
  EXPECT_EQ(FindDataDir(), "/from/env");
  unsetenv("DACTYL_DATA");
}

TEST(DataPathsTest, BuildTreeFindsTheSourceData) {
  // The test binary is not installed: the source tree it was built from
  // holds alphabets/ and assets/.
  unsetenv("DACTYL_DATA");
  const std::string dir = FindDataDir();
  ASSERT_FALSE(dir.empty());
  struct stat st;
  EXPECT_EQ(stat(DefaultHandModelPath(dir).c_str(), &st), 0) << dir;
}

TEST(DataPathsTest, AlphabetByPathOrByBundledName) {
  testing::TempDir data;
  ASSERT_EQ(mkdir(data.File("alphabets").c_str(), 0755), 0);
  ASSERT_EQ(mkdir(data.File("alphabets/demo").c_str(), 0755), 0);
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
  ASSERT_EQ(mkdir(data.File("alphabets").c_str(), 0755), 0);
  ASSERT_EQ(mkdir(data.File("alphabets/demo").c_str(), 0755), 0);
  testing::WriteAll(data.File("alphabets/demo/alphabet.json"), "{}");
  // Beside the program's working folder: a demo/ without a manifest and a
  // file named like the alphabet.
  ASSERT_EQ(mkdir(work.File("demo").c_str(), 0755), 0);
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
