// SPDX-License-Identifier: MIT
// Where a command may write. An output names its format by its extension,
// and no output replaces a file of the alphabet being read: an author's
// manifest, gestures and release table are never overwritten by a render
// or an export, whatever path (./A.xml, a/../A.xml, a symbolic link) names
// them.
#ifndef DACTYL_APPS_DACTYL_OUTPUT_FILES_H_
#define DACTYL_APPS_DACTYL_OUTPUT_FILES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "dactyl/motion/alphabet.h"

namespace dactyl::cli {

// True when `path` ends in one of `extensions` (".png", or ".PNG") after
// at least one other character. Otherwise prints
// "dactyl: PATH: the file name must end in .glb, .gltf or .bvh" and returns
// false.
bool CheckExtension(const std::string& path, const std::vector<std::string>& extensions);

// True when `path` is a folder. Otherwise prints "dactyl: FLAG: no such
// folder: PATH" (or "not a folder") and returns false.
bool CheckFolder(const std::string& flag, const std::string& path);

// The files of one alphabet folder: its manifest, every letter's gesture
// file and the release table the manifest names.
class AlphabetFiles {
 public:
  AlphabetFiles(const std::string& dir, const Alphabet& alphabet);

  // What `path` is to the alphabet ("the manifest", "the gesture file of
  // letter 'A'", "the release table"), or "" when it is none of its files.
  // Existing files are compared by device and inode (so links and other
  // spellings of the path are caught); a file the alphabet names but lacks
  // by its folder's real path and its name.
  std::string RoleOf(const std::string& path) const;

  // False after printing "dactyl: FLAG: refusing to overwrite PATH: it is
  // ROLE of the alphabet" when `path` is one of the alphabet's files.
  bool CheckNotOverwritten(const std::string& flag, const std::string& path) const;

 private:
  struct File {
    std::string role;
    bool exists = false;
    uint64_t device = 0;
    uint64_t inode = 0;
    std::string real_name;  // For a file that does not exist.
  };
  std::vector<File> files_;
};

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_OUTPUT_FILES_H_
