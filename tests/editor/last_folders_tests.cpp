// SPDX-License-Identifier: MIT
// The file dialogs' last folders: kept a kind each, across sessions.
#include "dactyl/editor/last_folders.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace dactyl::editor {
namespace {

using testing::ReadAll;
using testing::TempDir;

TEST(LastFolders, KeepsTheFolderOfEachKindAcrossSessions) {
  TempDir dir;
  const std::string file = dir.File("config/last-folders.txt");
  {
    LastFolders folders(file);
    EXPECT_EQ(folders.Get("export"), "");
    folders.Remember("export", "/tmp/words/hello.glb");
    folders.Remember("alphabet", "/home/me/alphabets/german/");  // Where the alphabet is.
    folders.Remember("export", "/tmp/other/x.gif");
  }
  EXPECT_EQ(ReadAll(file), "alphabet\t/home/me/alphabets\nexport\t/tmp/other\n");
  LastFolders again(file);
  EXPECT_EQ(again.Get("export"), "/tmp/other");
  EXPECT_EQ(again.Get("alphabet"), "/home/me/alphabets");
  EXPECT_EQ(again.Get("text"), "");
}

TEST(LastFolders, TakesARelativePathFromTheWorkingFolderAndRefusesLineBreaks) {
  TempDir dir;
  LastFolders folders(dir.File("last-folders.txt"));
  folders.Remember("text", "notes.txt");
  const std::string working = folders.Get("text");
  ASSERT_FALSE(working.empty());
  EXPECT_EQ(working.front(), '/');
  folders.Remember("text", "/a/b\n/c.txt");  // Cannot be one line: not kept.
  EXPECT_EQ(folders.Get("text"), working);
  folders.Remember("", "/a/b.txt");
  EXPECT_EQ(folders.Get(""), "");
  folders.Remember("landmarks", "/hand.json");
  EXPECT_EQ(folders.Get("landmarks"), "/");
}

}  // namespace
}  // namespace dactyl::editor
