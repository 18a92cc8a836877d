// SPDX-License-Identifier: MIT
#include "dactyl/editor/text_diff.h"

#include <algorithm>
#include <vector>

namespace dactyl::editor {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    lines.push_back(text.substr(at, end == std::string::npos ? end : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return lines;
}

}  // namespace

std::string LineDiff(const std::string& ours, const std::string& theirs, int max_lines) {
  const std::vector<std::string> a = Lines(ours), b = Lines(theirs);
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  if (n > max_lines || m > max_lines) {
    return "(too long to compare line by line: " + std::to_string(n) + " and " + std::to_string(m) +
           " lines)\n";
  }
  // Longest common subsequence of lines, from the ends.
  std::vector<int> lcs(static_cast<size_t>(n + 1) * (m + 1), 0);
  auto at = [&](int i, int j) -> int& { return lcs[static_cast<size_t>(i) * (m + 1) + j]; };
  for (int i = n - 1; i >= 0; --i) {
    for (int j = m - 1; j >= 0; --j) {
      at(i, j) = a[i] == b[j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
    }
  }
  std::string out;
  bool in_run = false;
  int i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      in_run = false;
      ++i, ++j;
      continue;
    }
    if (!in_run) out += "@@ line " + std::to_string(i + 1) + "\n";
    in_run = true;
    if (j < m && (i == n || at(i, j + 1) >= at(i + 1, j))) {
      out += "+ " + b[j++] + "\n";
    } else {
      out += "- " + a[i++] + "\n";
    }
  }
  return out;
}

}  // namespace dactyl::editor
