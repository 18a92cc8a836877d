// SPDX-License-Identifier: MIT
#include "io/json_util.h"

#include <cmath>

#include "dactyl/io/file_util.h"

namespace dactyl::internal {

bool ParseJsonObject(const std::string& text, const std::string& path, nlohmann::json* out,
                     Problems* problems) {
  try {
    *out = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5:
    // syntax error while parsing ..." -> keep what follows the position.
    const size_t colon = what.find(": ", what.find("column"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    problems->AddError(path, LineOfOffset(text, e.byte > 0 ? e.byte - 1 : 0),
                       "not valid JSON: " + what);
    return false;
  } catch (const nlohmann::json::out_of_range& e) {
    // "number overflow parsing '1e400'": no position, so find the number.
    const std::string what = e.what();
    const size_t open = what.find('\'');
    const size_t close = open == std::string::npos ? open : what.find('\'', open + 1);
    std::string number;
    if (close != std::string::npos) number = what.substr(open + 1, close - open - 1);
    const size_t at = number.empty() ? std::string::npos : text.find(number);
    problems->AddError(path, at == std::string::npos ? 0 : LineOfOffset(text, at),
                       "number out of range: '" + number.substr(0, 40) + "'");
    return false;
  }
  if (!out->is_object()) {
    problems->AddError(path, 1, "expected a JSON object");
    return false;
  }
  return true;
}

JsonLines::JsonLines(const std::string& text) {
  int line = 1;
  const size_t n = text.size();
  for (size_t i = 0; i < n; ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '"') continue;
    // A string: find its closing quote, stepping over escapes.
    const size_t start = i + 1;
    const int start_line = line;
    size_t end = start;
    while (end < n && text[end] != '"') {
      if (text[end] == '\n') ++line;
      end += text[end] == '\\' ? 2 : 1;
    }
    if (end >= n) break;
    i = end;
    // Only a key is followed by a colon.
    size_t next = end + 1;
    while (next < n &&
           (text[next] == ' ' || text[next] == '\t' || text[next] == '\n' || text[next] == '\r')) {
      ++next;
    }
    if (next < n && text[next] == ':') {
      lines_[text.substr(start, end - start)].push_back(start_line);
    }
  }
}

int JsonLines::Of(std::string_view key, int occurrence) const {
  const auto it = lines_.find(std::string(key));
  if (it == lines_.end() || occurrence < 0 || occurrence >= static_cast<int>(it->second.size())) {
    return 0;
  }
  return it->second[occurrence];
}

bool GetNumber(const nlohmann::json& j, double* value) {
  if (!j.is_number()) return false;
  const double v = j.get<double>();
  if (!std::isfinite(v)) return false;
  *value = v;
  return true;
}

bool CheckFormatAndVersion(const nlohmann::json& j, const JsonLines& lines, const std::string& path,
                           const char* format, int version, Problems* problems) {
  if (!j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != format) {
    problems->AddError(path, lines.Of("format"),
                       std::string("'format' must be \"") + format + "\"");
    return false;
  }
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<long long>() != version) {
    problems->AddError(path, lines.Of("version"), "'version' must be " + std::to_string(version));
    return false;
  }
  return true;
}

}  // namespace dactyl::internal
