// SPDX-License-Identifier: MIT
// The editor's problem list follows the document: "the alphabet has no
// letters" goes once a letter is added (it stayed).
#include "dactyl/editor/problem_list.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace dactyl::editor {
namespace {

TEST(ProblemListTest, WholeAlphabetChecksFollowTheDocument) {
  Alphabet empty;
  empty.name = "New alphabet";
  Problems loaded = ValidateAlphabet(empty, "dir");
  loaded.AddError("dir/B.xml", 3, "phase 1: missing <wrist_x>");
  ASSERT_NE(loaded.ToString().find("the alphabet has no letters"), std::string::npos);
  Alphabet one = empty;
  one.letters.push_back(testing::LoadFixture().letters[0]);
  const Problems files = WithoutWholeAlphabetChecks(loaded, empty, "dir");
  const Problems now = CurrentProblems(files, one, "dir");
  EXPECT_EQ(now.ToString().find("no letters"), std::string::npos) << now.ToString();
  EXPECT_NE(now.ToString().find("B.xml:3: error"), std::string::npos);  // The file's stay.
  // Two identical letters: the check is made on the document as it is.
  Alphabet twice = one;
  twice.letters.push_back(one.letters[0]);
  twice.letters[1].name = "Q";
  twice.letters[1].file = "Q.xml";
  EXPECT_NE(CurrentProblems(files, twice, "dir").ToString().find("identical"), std::string::npos);
}

}  // namespace
}  // namespace dactyl::editor
