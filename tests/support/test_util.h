// SPDX-License-Identifier: MIT
// Paths and small helpers shared by the runtime tests.
#ifndef DACTYL_TESTS_SUPPORT_TEST_UTIL_H_
#define DACTYL_TESTS_SUPPORT_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <stdlib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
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
  std::ifstream in(std::filesystem::u8path(path), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteAll(const std::string& path, const std::string& text) {
  std::ofstream(std::filesystem::u8path(path), std::ios::binary) << text;
}

// The names in folder `dir` (with . and ..).
inline std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code error;
  std::filesystem::directory_iterator it(std::filesystem::u8path(dir), error);
  if (error) return names;
  names = {".", ".."};
  for (const auto& entry : it) names.push_back(entry.path().filename().u8string());
  return names;
}

// Sets (or, with nullptr, removes) an environment variable of this process.
inline void SetEnvironment(const char* name, const char* value) {
#ifdef _WIN32
  _putenv_s(name, value != nullptr ? value : "");
#else
  if (value != nullptr) {
    setenv(name, value, 1);
  } else {
    unsetenv(name);
  }
#endif
}

// Copies what folder `from` holds into the existing folder `to`, as
// `cp -r FROM/. TO` does; false when it cannot.
inline bool CopyFolderContents(const std::string& from, const std::string& to) {
  std::error_code error;
  std::filesystem::copy(std::filesystem::u8path(from), std::filesystem::u8path(to),
                        std::filesystem::copy_options::recursive, error);
  return !error;
}

// A fresh empty folder in the system's temporary folder (/tmp, or $TMPDIR;
// %TEMP% on Windows), removed with the object.
class TempDir {
 public:
  TempDir() {
    namespace fs = std::filesystem;
    static std::atomic<unsigned> counter{0};
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    for (;;) {
      const fs::path candidate = fs::temp_directory_path() / ("dactyl-test-" + std::to_string(now) +
                                                              "-" + std::to_string(counter++));
      if (fs::create_directory(candidate)) {
        path_ = candidate.generic_u8string();
        break;
      }
    }
  }
  ~TempDir() {
    std::error_code error;
    std::filesystem::remove_all(std::filesystem::u8path(path_), error);
  }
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
