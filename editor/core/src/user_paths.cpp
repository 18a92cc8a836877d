// SPDX-License-Identifier: MIT
#include "dactyl/editor/user_paths.h"

#include <sys/stat.h>

#include <cstdlib>

namespace dactyl::editor {
namespace {

// $variable/dactyl, else $HOME/fallback/dactyl.
std::string XdgDir(const char* variable, const char* fallback) {
  if (const char* dir = std::getenv(variable); dir && *dir) {
    return std::string(dir) + "/dactyl";
  }
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/tmp") + "/" + fallback + "/dactyl";
}

}  // namespace

std::string UserConfigDir() { return XdgDir("XDG_CONFIG_HOME", ".config"); }
std::string UserStateDir() { return XdgDir("XDG_STATE_HOME", ".local/state"); }

bool MakeDirs(const std::string& path, unsigned mode) {
  for (size_t at = 1; at <= path.size(); ++at) {
    if (at == path.size() || path[at] == '/') {
      const std::string part = path.substr(0, at);
      struct stat st;
      if (stat(part.c_str(), &st) != 0) mkdir(part.c_str(), mode);
    }
  }
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace dactyl::editor
