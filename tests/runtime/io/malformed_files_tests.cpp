// SPDX-License-Identifier: MIT
// The malformed-file corpus (tests/data/malformed): every file must give its
// expected message (file:line: what is wrong) and never crash.
#include <dirent.h>
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include <fstream>
#include <string>
#include <vector>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/gesture_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/release_table_io.h"
#include "test_util.h"

namespace dactyl {
namespace {

struct Case {
  std::string file;
  std::string expected;
};

std::vector<Case> ReadCases() {
  std::vector<Case> cases;
  std::ifstream in(testing::TestData("malformed/expected.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) continue;
    cases.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

Problems Parse(const std::string& file) {
  const std::string text = testing::ReadAll(testing::TestData("malformed/" + file));
  auto starts = [&](const char* prefix) { return file.rfind(prefix, 0) == 0; };
  if (starts("gesture_")) return ParseGesture(text, file).problems;
  if (starts("release_")) return ParseReleaseTable(text, file).problems;
  if (starts("manifest_")) return ParseManifest(text, file).problems;
  if (starts("hand_")) return ParseHandModel(text, file).problems;
  ADD_FAILURE() << "no loader for " << file;
  return {};
}

// Shown by gtest when a case fails.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class MalformedFileTest : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedFileTest, GivesItsExpectedMessage) {
  const Case& c = GetParam();
  const Problems problems = Parse(c.file);
  ASSERT_TRUE(problems.HasErrors()) << c.file << " loaded without errors";
  std::string first_error;
  for (const Problem& p : problems) {
    if (p.severity == Severity::kError) {
      first_error = p.ToString();
      break;
    }
  }
  EXPECT_EQ(first_error, c.expected) << "all problems:\n" << problems.ToString();
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedFileTest, ::testing::ValuesIn(ReadCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.file;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

TEST(MalformedCorpusTest, EveryFileInTheFolderHasAnExpectation) {
  const std::vector<Case> cases = ReadCases();
  std::set<std::string> listed;
  for (const Case& c : cases) listed.insert(c.file);
  EXPECT_EQ(listed.size(), cases.size()) << "a file is listed twice";
  std::set<std::string> present;
  DIR* dir = opendir(testing::TestData("malformed").c_str());
  ASSERT_NE(dir, nullptr);
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name[0] != '.' && name != "expected.txt") present.insert(name);
  }
  closedir(dir);
  EXPECT_EQ(present, listed);
  EXPECT_GE(present.size(), 37u);
}

}  // namespace
}  // namespace dactyl
