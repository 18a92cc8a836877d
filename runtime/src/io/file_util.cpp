// SPDX-License-Identifier: MIT
// The system-free part of file_util.h; reading and writing a file are
// platform_posix.cpp's and platform_windows.cpp's.
#include "dactyl/io/file_util.h"

#include <algorithm>
#include <cctype>

namespace dactyl {

FileStamp StampOf(std::string_view content) {
  FileStamp stamp;
  stamp.exists = true;
  stamp.size = content.size();
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : content) {
    h ^= c;
    h *= 1099511628211ull;
  }
  stamp.hash = h;
  return stamp;
}

FileStamp StampFile(const std::string& path, size_t max_bytes) {
  std::string content;
  Problems problems;
  bool missing = false;
  if (ReadFile(path, &content, &problems, max_bytes, &missing)) return StampOf(content);
  FileStamp stamp;
  if (!missing) {
    stamp.exists = true;
    stamp.size = UINT64_MAX;  // Unreadable: equal to no content's stamp.
  }
  return stamp;
}

Problems WriteFileIfChanged(const std::string& path, const std::string& content, bool* written) {
  if (written != nullptr) *written = false;
  std::string existing;
  Problems ignored;
  if (ReadFile(path, &existing, &ignored) && existing == content) return {};
  Problems problems = WriteFileAtomic(path, content);
  if (written != nullptr) *written = !problems.HasErrors();
  return problems;
}

std::string JoinPath(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  if (dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

bool HasExtension(const std::string& path, const std::string& extension) {
  if (path.size() <= extension.size()) return false;
  const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  const size_t start = path.size() - extension.size();
  for (size_t i = 0; i < extension.size(); ++i) {
    if (lower(path[start + i]) != lower(extension[i])) return false;
  }
  return true;
}

int LineOfOffset(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

}  // namespace dactyl
