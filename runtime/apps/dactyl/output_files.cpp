// SPDX-License-Identifier: MIT
#include "output_files.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <cstdio>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"

namespace dactyl::cli {
namespace {

// The real path of `path`'s folder followed by its name, or "" when the
// folder does not exist.
std::string RealName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  char* real = realpath(folder.c_str(), nullptr);
  if (real == nullptr) return "";
  const std::string name = JoinPath(real, path.substr(slash + 1));
  free(real);
  return name;
}

}  // namespace

bool CheckExtension(const std::string& path, const std::vector<std::string>& extensions) {
  std::string listed;
  for (const std::string& ext : extensions) {
    if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
      return true;
    }
    listed += (listed.empty() ? "" : " or ") + ext;
  }
  std::fprintf(stderr, "dactyl: %s: the file name must end in %s\n", path.c_str(), listed.c_str());
  return false;
}

bool CheckFolder(const std::string& flag, const std::string& path) {
  struct stat st;
  const bool exists = stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) return true;
  std::fprintf(stderr, "dactyl: %s: %s: %s\n", flag.c_str(),
               exists ? "not a folder" : "no such folder", path.c_str());
  return false;
}

AlphabetFiles::AlphabetFiles(const std::string& dir, const Alphabet& alphabet) {
  auto add = [&](const std::string& name, const std::string& role) {
    const std::string path = JoinPath(dir, name);
    File file;
    file.role = role;
    struct stat st;
    file.exists = stat(path.c_str(), &st) == 0;
    if (file.exists) {
      file.device = st.st_dev;
      file.inode = st.st_ino;
    } else {
      file.real_name = RealName(path);
    }
    files_.push_back(file);
  };
  add(kManifestFileName, "the manifest");
  for (const Letter& letter : alphabet.letters) {
    add(letter.file, "the gesture file of letter '" + letter.name + "'");
  }
  add(alphabet.release_table_file, "the release table");
}

std::string AlphabetFiles::RoleOf(const std::string& path) const {
  struct stat st;
  const bool exists = stat(path.c_str(), &st) == 0;
  const std::string real_name = exists ? "" : RealName(path);
  for (const File& file : files_) {
    if (exists ? file.exists && file.device == st.st_dev && file.inode == st.st_ino
               : !file.exists && !real_name.empty() && file.real_name == real_name) {
      return file.role;
    }
  }
  return "";
}

bool AlphabetFiles::CheckNotOverwritten(const std::string& flag, const std::string& path) const {
  const std::string role = RoleOf(path);
  if (role.empty()) return true;
  std::fprintf(stderr, "dactyl: %s: refusing to overwrite %s: it is %s of the alphabet\n",
               flag.c_str(), path.c_str(), role.c_str());
  return false;
}

}  // namespace dactyl::cli
