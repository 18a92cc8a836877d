// SPDX-License-Identifier: MIT
#include "dactyl/editor/last_folders.h"

#include <filesystem>
#include <system_error>

#include "dactyl/editor/user_paths.h"
#include "dactyl/io/file_util.h"

namespace dactyl::editor {
namespace {

// The folder `path` (a file or a folder, relative to the working folder)
// is in, absolute; empty for an empty path.
std::string FolderOf(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  if (path.empty()) return "";
  std::error_code error;
  const std::filesystem::path absolute =
      std::filesystem::absolute(std::filesystem::u8path(path), error);
  if (error) return "";
  return absolute.lexically_normal().parent_path().u8string();
}

}  // namespace

LastFolders::LastFolders(std::string file) : file_(std::move(file)) {}

void LastFolders::Load() {
  if (loaded_) return;
  loaded_ = true;
  if (file_.empty()) file_ = UserConfigDir() + "/last-folders.txt";
  std::string text;
  Problems ignored;
  if (!ReadFile(file_, &text, &ignored)) return;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    const size_t tab = line.find('\t');
    if (tab != std::string::npos && tab > 0 && tab + 1 < line.size()) {
      folders_[line.substr(0, tab)] = line.substr(tab + 1);
    }
    at = end + 1;
  }
}

std::string LastFolders::Get(const std::string& kind) {
  Load();
  const auto it = folders_.find(kind);
  return it == folders_.end() ? "" : it->second;
}

void LastFolders::Remember(const std::string& kind, const std::string& path) {
  Load();
  const std::string folder = FolderOf(path);
  // A line a kind: neither may hold a line break, nor the kind a tab.
  if (folder.empty() || kind.empty() || folder.find('\n') != std::string::npos ||
      kind.find_first_of("\t\n") != std::string::npos) {
    return;
  }
  if (folders_[kind] == folder) return;
  folders_[kind] = folder;
  std::string text;
  for (const auto& [k, f] : folders_) text += k + "\t" + f + "\n";
  const size_t slash = file_.find_last_of('/');
  if (slash == std::string::npos || MakeDirs(file_.substr(0, slash))) {
    WriteFileIfChanged(file_, text, nullptr);
  }
}

}  // namespace dactyl::editor
