// SPDX-License-Identifier: MIT
// Paths and small helpers shared by the runtime tests.
#ifndef DACTYL_TESTS_SUPPORT_TEST_UTIL_H_
#define DACTYL_TESTS_SUPPORT_TEST_UTIL_H_

#include <dirent.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/hand_model_io.h"

namespace dactyl::testing {

inline std::string TestData(const std::string& name) {
  return std::string(DACTYL_TEST_DATA_DIR) + "/" + name;
}
inline std::string FixtureDir() { return TestData("fixture"); }
inline std::string SourcePath(const std::string& name) {
  return std::string(DACTYL_SOURCE_DIR) + "/" + name;
}

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteAll(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The names in folder `dir` (with . and ..).
inline std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) names.push_back(e->d_name);
    closedir(d);
  }
  return names;
}

// A fresh empty folder under /tmp, removed with the object.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/dactyl-test-XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline Alphabet LoadFixture() {
  Result<Alphabet> a = LoadAlphabet(FixtureDir());
  EXPECT_TRUE(a.ok()) << a.problems.ToString();
  return *a.value;
}

inline HandModel LoadBundledHand() {
  Result<HandModel> h = LoadHandModel(SourcePath("assets/hand/hand.json"));
  EXPECT_TRUE(h.ok()) << h.problems.ToString();
  return *h.value;
}

// A test with the bundled hand model and the fixture alphabet loaded.
class HandAndFixtureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadBundledHand();
    fixture_ = LoadFixture();
  }
  HandModel model_;
  Alphabet fixture_;
};

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_SUPPORT_TEST_UTIL_H_
