// SPDX-License-Identifier: MIT
// Command-line parsing shared by dactyl and dactyl-play.
#ifndef DACTYL_APPS_DACTYL_ARGS_H_
#define DACTYL_APPS_DACTYL_ARGS_H_

#include <map>
#include <string>
#include <vector>

namespace dactyl::cli {

// Command-line words split into positional arguments and --options.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // "--speed" -> "2".
  bool help = false;

  bool Has(const std::string& option) const { return options.count(option) > 0; }
  std::string Get(const std::string& option, const std::string& fallback = "") const;
};

// Splits argv[first..] into Args. `with_value` lists the options that take a
// value; `flags` those that do not. On an unknown option or a missing value
// prints a message naming it and returns false.
bool ParseArgs(int argc, char** argv, int first,
               const std::vector<std::string>& with_value,
               const std::vector<std::string>& flags, Args* args);

// Parses "WIDTHxHEIGHT" with both in [min, max]; false otherwise.
bool ParseSize(const std::string& text, int min, int max, int* width, int* height);

// Exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitProblems = 1;  // The data has errors.
inline constexpr int kExitUsage = 2;     // The command line is wrong.

// Parses all of `text` as a number in [lo, hi] into `value`.
bool ParseNumber(const std::string& text, float lo, float hi, float* value);

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_ARGS_H_
