// SPDX-License-Identifier: MIT
#include "json_util.h"

#include <cmath>

#include "dactyl/file_util.h"

namespace dactyl::internal {

bool ParseJsonObject(const std::string& text, const std::string& path,
                     nlohmann::json* out, Problems* problems) {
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
  }
  if (!out->is_object()) {
    problems->AddError(path, 1, "expected a JSON object");
    return false;
  }
  return true;
}

int JsonLines::Of(std::string_view key, int occurrence) const {
  const std::string needle = "\"" + std::string(key) + "\"";
  int found = 0;
  for (size_t at = text_.find(needle); at != std::string::npos;
       at = text_.find(needle, at + needle.size())) {
    // Only a key is followed by a colon.
    size_t next = at + needle.size();
    while (next < text_.size() &&
           (text_[next] == ' ' || text_[next] == '\t' || text_[next] == '\n' ||
            text_[next] == '\r')) {
      ++next;
    }
    if (next >= text_.size() || text_[next] != ':') continue;
    if (found++ == occurrence) return LineOfOffset(text_, at);
  }
  return 0;
}

bool GetNumber(const nlohmann::json& j, double* value) {
  if (!j.is_number()) return false;
  const double v = j.get<double>();
  if (!std::isfinite(v)) return false;
  *value = v;
  return true;
}

}  // namespace dactyl::internal
