// SPDX-License-Identifier: MIT
// LastFolders: the folder each kind of the editor's file dialogs last used
// ("alphabet", "export", "text", "landmarks"), so that the next one opens
// there, in this session and the next. Kept in
// UserConfigDir()/last-folders.txt, a line a kind: "kind<TAB>folder".
#ifndef DACTYL_EDITOR_LAST_FOLDERS_H_
#define DACTYL_EDITOR_LAST_FOLDERS_H_

#include <map>
#include <string>

namespace dactyl::editor {

class LastFolders {
 public:
  // Reads `file` (empty: UserConfigDir()/last-folders.txt, read at the
  // first Get or Remember); a missing or unreadable file is no folder yet.
  explicit LastFolders(std::string file = "");

  // The folder dialogs of `kind` last used; empty when none did.
  std::string Get(const std::string& kind);
  // `path` (a file or a folder) was used in a dialog of `kind`: the
  // folder that holds it is where the next one opens (a relative path is
  // taken from the working folder). Written at once.
  void Remember(const std::string& kind, const std::string& path);

 private:
  void Load();

  std::string file_;
  bool loaded_ = false;
  std::map<std::string, std::string> folders_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_LAST_FOLDERS_H_
