// SPDX-License-Identifier: MIT
#include "text_input.h"

#include <cstdio>

#include "dactyl/file_util.h"
#include "dactyl/problem.h"

namespace dactyl::cli {

bool GatherText(const Args& args, size_t first_positional, std::string* text) {
  text->clear();
  auto append = [&](const std::string& part) {
    if (!text->empty()) *text += ' ';
    *text += part;
  };
  if (args.Has("--file")) {
    std::string contents;
    Problems problems;
    if (!ReadFile(args.Get("--file"), &contents, &problems, kMaxTextBytes)) {
      for (const Problem& p : problems) {
        std::fprintf(stderr, "%s\n", p.ToString().c_str());
      }
      return false;
    }
    append(contents);
  }
  if (args.Has("--text")) append(args.Get("--text"));
  for (size_t i = first_positional; i < args.positional.size(); ++i) {
    append(args.positional[i]);
  }
  if (text->size() > kMaxTextBytes) {
    std::fprintf(stderr, "dactyl: the text is too long to spell (%zu bytes; the limit is %zu)\n",
                 text->size(), kMaxTextBytes);
    return false;
  }
  return true;
}

}  // namespace dactyl::cli
