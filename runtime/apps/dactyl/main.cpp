// SPDX-License-Identifier: MIT
// dactyl: the command-line tool. `dactyl --help` lists the commands.
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "command.h"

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

}  // namespace dactyl::cli

namespace {

constexpr const char* kUsage = R"(Usage: dactyl COMMAND [OPTIONS]

Dactyl turns text into a 3D hand that fingerspells it.

Commands:
  check DIR             validate an alphabet: list every problem; the exit
                        status is 1 when there are errors
  spell DIR TEXT...     print the timeline of TEXT spelled with the alphabet:
                        each letter's start, duration, hold and release

DIR is an alphabet folder (holding alphabet.json) or the name of a bundled
alphabet, such as "international".

Run "dactyl COMMAND --help" for a command's options.
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace dactyl::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "-h" || command == "--help" || command == "help") {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (command == "--version") {
    std::puts("dactyl 0.1.0");
    return kExitOk;
  }
  if (command == "check") return RunCheck(argc, argv);
  if (command == "spell") return RunSpell(argc, argv);
  std::fprintf(stderr, "dactyl: unknown command '%s' (see dactyl --help)\n",
               command.c_str());
  return kExitUsage;
}
