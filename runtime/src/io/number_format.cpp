// SPDX-License-Identifier: MIT
#include "io/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace dactyl::internal {

std::string FormatFloat(float value) {
  if (value == 0) value = 0;  // Turns -0 into 0.
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

bool ParseFloat(std::string_view text, float* value, bool* out_of_range) {
  if (out_of_range != nullptr) *out_of_range = false;
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return false;  // "+-5"
  }
  if (text.empty()) return false;
  // from_chars also takes "inf" and "nan"; only digits may start a number.
  const char c = text.front() == '-' && text.size() > 1 ? text[1] : text.front();
  if (!(c >= '0' && c <= '9') && c != '.') return false;
  float parsed = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (result.ptr != text.data() + text.size()) return false;
  if (result.ec == std::errc::result_out_of_range) {
    if (out_of_range != nullptr) *out_of_range = true;
    return false;
  }
  if (result.ec != std::errc()) return false;
  if (!std::isfinite(parsed)) return false;
  *value = parsed;
  return true;
}

double FloatToShortDouble(float value) { return std::strtod(FormatFloat(value).c_str(), nullptr); }

}  // namespace dactyl::internal
