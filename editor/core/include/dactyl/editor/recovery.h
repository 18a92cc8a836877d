// SPDX-License-Identifier: MIT
// Crash recovery: the editor periodically writes the document it holds to a
// recovery folder of its own (never over the user's files); after a crash
// the next start finds it and offers to restore it. A clean save or close
// removes it.
#ifndef DACTYL_EDITOR_RECOVERY_H_
#define DACTYL_EDITOR_RECOVERY_H_

#include <optional>
#include <string>

#include "dactyl/io/reference_images_io.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

class Recovery {
 public:
  // `root` holds one folder per alphabet (default: RecoveryRoot()).
  explicit Recovery(std::string root) : root_(std::move(root)) {}

  // $XDG_STATE_HOME/dactyl/recovery, or ~/.local/state/dactyl/recovery.
  static std::string DefaultRoot();

  // The recovery folder for the alphabet at `dir` (by its absolute path).
  std::string FolderFor(const std::string& dir) const;
  // Writes `alphabet` and its letters' reference images (atomically, file
  // by file) as the recovery of `dir`.
  Problems Write(const std::string& dir, const Alphabet& alphabet,
                 const ReferenceImages& references = {}) const;
  // The recovered alphabet of `dir`, if there is one that loads.
  std::optional<Alphabet> Read(const std::string& dir) const;
  // Its reference images; nothing when the recovery holds none (one
  // written before they were kept) or they do not load.
  std::optional<ReferenceImages> ReadReferences(const std::string& dir) const;
  void Remove(const std::string& dir) const;

 private:
  std::string root_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_RECOVERY_H_
