// SPDX-License-Identifier: MIT
// nlohmann-json helpers shared by the JSON loaders: parse errors with
// lines, and the line where a key is written (nlohmann keeps no positions).
#ifndef DACTYL_SRC_IO_JSON_UTIL_H_
#define DACTYL_SRC_IO_JSON_UTIL_H_

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "dactyl/problem.h"

namespace dactyl::internal {

// Parses `text` as one JSON object into `out`; false after an error naming
// the line.
bool ParseJsonObject(const std::string& text, const std::string& path, nlohmann::json* out,
                     Problems* problems);

// Finds where keys are written in a JSON text: one pass over the text when
// made, so that asking for each of many keys stays linear.
class JsonLines {
 public:
  explicit JsonLines(const std::string& text);
  // Line of the `occurrence`-th (0-based) appearance of "key" as a key, or 0.
  // Keys are matched as written (escapes are not decoded).
  int Of(std::string_view key, int occurrence = 0) const;

 private:
  std::unordered_map<std::string, std::vector<int>> lines_;
};

// Runs `parse` (returning Result<T>) and turns a stray nlohmann exception
// into an error naming `path`. The loaders type-check every value before
// using it; this is their last line of defence.
template <typename T, typename Parse>
Result<T> GuardJson(const std::string& path, Parse parse) {
  try {
    return parse();
  } catch (const nlohmann::json::exception& e) {
    Result<T> result;
    result.problems.AddError(path, 0, std::string("unexpected JSON: ") + e.what());
    return result;
  }
}

// The header every Dactyl JSON file starts with: "format" must be the
// string `format` and "version" the integer `version`; false after an
// error at the key's line ("'format' must be \"...\"", "'version' must be
// N").
bool CheckFormatAndVersion(const nlohmann::json& j, const JsonLines& lines, const std::string& path,
                           const char* format, int version, Problems* problems);

// `j` as a finite number, or false.
bool GetNumber(const nlohmann::json& j, double* value);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_IO_JSON_UTIL_H_
