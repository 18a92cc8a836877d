// SPDX-License-Identifier: MIT
// Where the editor keeps its own files (recent folders, window size,
// recovery), following the XDG base directories, and creating folders.
#ifndef DACTYL_EDITOR_USER_PATHS_H_
#define DACTYL_EDITOR_USER_PATHS_H_

#include <string>

namespace dactyl::editor {

// $XDG_CONFIG_HOME/dactyl, else ~/.config/dactyl.
std::string UserConfigDir();
// $XDG_STATE_HOME/dactyl, else ~/.local/state/dactyl.
std::string UserStateDir();

// Creates `path` and any missing parents with `mode`; true when the folder
// exists afterwards.
bool MakeDirs(const std::string& path, unsigned mode = 0755);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_USER_PATHS_H_
