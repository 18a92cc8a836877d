// SPDX-License-Identifier: MIT
// A write that fails (here: the file size limit reached) reports the file
// and leaves the old one as it was, with no temporary file behind. (Kills
// at every write, fsync and rename of a save: tests/crash_save_test.sh.)
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "dactyl/io/file_util.h"
#include "test_util.h"

namespace dactyl {
namespace {

TEST(CrashSafeSaveTest, AFailedWriteReportsTheFileAndKeepsTheOldOne) {
  testing::TempDir dir;
  const std::string path = dir.File("A.xml");
  ASSERT_FALSE(WriteFileAtomic(path, "old contents\n").HasErrors());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Files may not grow past 1 KB in this process: the write fails.
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1024, 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
    const Problems p = WriteFileAtomic(path, std::string(100000, 'x'));
    const bool named = p.HasErrors() && p[0].ToString().find(path + ": error: cannot write") == 0;
    _exit(named ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the failed write was not reported, naming the file";
  EXPECT_EQ(testing::ReadAll(path), "old contents\n");
  // No temporary file is left behind by a failure that was reported.
  int files = 0;
  for (const std::string& name : testing::ListDir(dir.path())) files += name != ".." && name != ".";
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace dactyl
