// SPDX-License-Identifier: MIT
#include "args.h"

#include <cstdlib>

#include <cstdio>

namespace dactyl::cli {

std::string Args::Get(const std::string& option,
                      const std::string& fallback) const {
  const auto it = options.find(option);
  return it == options.end() ? fallback : it->second;
}

bool ParseArgs(int argc, char** argv, int first,
               const std::vector<std::string>& with_value,
               const std::vector<std::string>& flags, Args* args) {
  auto listed = [](const std::vector<std::string>& list, const std::string& s) {
    for (const std::string& item : list) {
      if (item == s) return true;
    }
    return false;
  };
  bool only_positional = false;
  for (int i = first; i < argc; ++i) {
    std::string word = argv[i];
    if (only_positional || word.size() < 2 || word[0] != '-') {
      args->positional.push_back(word);
      continue;
    }
    if (word == "--") {
      only_positional = true;
      continue;
    }
    if (word == "-h" || word == "--help") {
      args->help = true;
      continue;
    }
    std::string value;
    const size_t equals = word.find('=');
    const bool inline_value = equals != std::string::npos;
    if (inline_value) {
      value = word.substr(equals + 1);
      word = word.substr(0, equals);
    }
    if (listed(flags, word) && !inline_value) {
      args->options[word] = "";
    } else if (listed(with_value, word)) {
      if (!inline_value) {
        if (i + 1 >= argc) {
          std::fprintf(stderr, "dactyl: option %s needs a value\n", word.c_str());
          return false;
        }
        value = argv[++i];
      }
      args->options[word] = value;
    } else {
      std::fprintf(stderr, "dactyl: unknown option '%s' (see --help)\n",
                   word.c_str());
      return false;
    }
  }
  return true;
}

bool ParseSize(const std::string& text, int min, int max, int* width,
               int* height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 ||
      (x != 'x' && x != 'X') || w < min || h < min || w > max || h > max) {
    return false;
  }
  *width = w;
  *height = h;
  return true;
}

bool ParseNumber(const std::string& text, float lo, float hi, float* value) {
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v >= lo && v <= hi)) return false;
  *value = v;
  return true;
}

}  // namespace dactyl::cli
