// SPDX-License-Identifier: MIT
#include "output_files.h"

#include <cstdio>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

namespace dactyl::cli {
namespace {

// The real path of `path`'s folder followed by its name, or "" when the
// folder does not exist.
std::string RealName(const std::string& path) {
  const size_t slash = path.find_last_of(kPathSeparators);
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  const std::string real = RealPath(folder);
  if (real.empty()) return "";
  return JoinPath(real, path.substr(slash + 1));
}

}  // namespace

bool CheckExtension(const std::string& path, const std::vector<std::string>& extensions) {
  std::string listed;
  for (const std::string& ext : extensions) {
    if (HasExtension(path, ext)) return true;
  }
  for (size_t k = 0; k < extensions.size(); ++k) {
    listed += (k == 0 ? "" : k + 1 == extensions.size() ? " or " : ", ") + extensions[k];
  }
  std::fprintf(stderr, "dactyl: %s: the file name must end in %s\n", path.c_str(), listed.c_str());
  return false;
}

bool CheckFolder(const std::string& flag, const std::string& path) {
  const PathInfo info = StatPath(path);
  const bool exists = info.exists;
  if (info.is_folder) return true;
  std::fprintf(stderr, "dactyl: %s: %s: %s\n", flag.c_str(),
               exists ? "not a folder" : "no such folder", path.c_str());
  return false;
}

AlphabetFiles::AlphabetFiles(const std::string& dir, const Alphabet& alphabet) {
  auto add = [&](const std::string& name, const std::string& role) {
    const std::string path = JoinPath(dir, name);
    File file;
    file.role = role;
    const PathInfo info = StatPath(path);
    file.exists = info.exists;
    if (file.exists) {
      file.device = info.device;
      file.inode = info.inode;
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
  const PathInfo info = StatPath(path);
  const bool exists = info.exists;
  const std::string real_name = exists ? "" : RealName(path);
  for (const File& file : files_) {
    if (exists ? file.exists && file.device == info.device && file.inode == info.inode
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
