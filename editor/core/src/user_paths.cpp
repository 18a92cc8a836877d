// SPDX-License-Identifier: MIT
#include "dactyl/editor/user_paths.h"

#include "dactyl/io/platform.h"

namespace dactyl::editor {
namespace {

// $variable/dactyl, else $HOME/fallback/dactyl. On Windows %APPDATA%
// (settings) or %LOCALAPPDATA% (state) takes the place of $HOME/fallback.
std::string XdgDir(const char* variable, const char* fallback) {
  if (const std::string dir = EnvironmentVariable(variable); !dir.empty()) return dir + "/dactyl";
#ifdef _WIN32
  const bool state = std::string(fallback).find("state") != std::string::npos;
  if (const std::string dir = EnvironmentVariable(state ? "LOCALAPPDATA" : "APPDATA");
      !dir.empty()) {
    return dir + "/dactyl";
  }
#endif
  const std::string home = EnvironmentVariable("HOME");
  return (home.empty() ? std::string("/tmp") : home) + "/" + fallback + "/dactyl";
}

}  // namespace

std::string UserConfigDir() { return XdgDir("XDG_CONFIG_HOME", ".config"); }
std::string UserStateDir() { return XdgDir("XDG_STATE_HOME", ".local/state"); }

bool MakeDirs(const std::string& path, unsigned mode) {
  for (size_t at = 1; at <= path.size(); ++at) {
    if (at == path.size() || IsPathSeparator(path[at])) {
      const std::string part = path.substr(0, at);
      if (!StatPath(part).exists) MakeFolder(part, mode);
    }
  }
  return StatPath(path).is_folder;
}

}  // namespace dactyl::editor
