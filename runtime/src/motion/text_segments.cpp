// SPDX-License-Identifier: MIT
#include "motion/text_segments.h"

#include <utf8proc.h>

#include <cstdlib>

namespace dactyl::internal {
namespace {

GraphemeKind Classify(utf8proc_int32_t cp) {
  switch (cp) {
    case '.':
    case '!':
    case '?':
    case 0x2026:
    case 0x203C:
    case 0x2047:
    case 0x3002:
    case 0xFF01:
    case 0xFF0E:
    case 0xFF1F:
      return GraphemeKind::kSentenceStop;
    case '\'':
    case 0x2019:
    case 0x02BC:  // Apostrophes: inside words.
      return GraphemeKind::kOther;
    default:
      break;
  }
  switch (utf8proc_category(cp)) {
    case UTF8PROC_CATEGORY_ZS:
    case UTF8PROC_CATEGORY_ZL:
    case UTF8PROC_CATEGORY_ZP:
    case UTF8PROC_CATEGORY_CC:
      return GraphemeKind::kSpace;
    case UTF8PROC_CATEGORY_PD:  // Dashes and hyphens separate words.
      return GraphemeKind::kSpace;
    case UTF8PROC_CATEGORY_PC:
    case UTF8PROC_CATEGORY_PS:
    case UTF8PROC_CATEGORY_PE:
    case UTF8PROC_CATEGORY_PI:
    case UTF8PROC_CATEGORY_PF:
    case UTF8PROC_CATEGORY_PO:
      return GraphemeKind::kClauseStop;
    default:
      return GraphemeKind::kOther;
  }
}

}  // namespace

std::string Fold(std::string_view utf8) {
  // ASCII needs neither normalization nor a table: the common case, fast.
  bool ascii = true;
  for (const char c : utf8) ascii &= static_cast<unsigned char>(c) < 0x80;
  if (ascii) {
    std::string out(utf8);
    for (char& c : out) {
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
  }
  utf8proc_uint8_t* nfc = nullptr;
  const utf8proc_ssize_t n =
      utf8proc_map(reinterpret_cast<const utf8proc_uint8_t*>(utf8.data()),
                   static_cast<utf8proc_ssize_t>(utf8.size()), &nfc,
                   static_cast<utf8proc_option_t>(UTF8PROC_STABLE | UTF8PROC_COMPOSE));
  if (n < 0) return std::string(utf8);
  std::string out;
  out.reserve(static_cast<size_t>(n));
  utf8proc_ssize_t i = 0;
  while (i < n) {
    utf8proc_int32_t cp = 0;
    const utf8proc_ssize_t len = utf8proc_iterate(nfc + i, n - i, &cp);
    if (len <= 0) break;  // Cannot happen after a successful map.
    utf8proc_uint8_t buf[4];
    const utf8proc_ssize_t m = utf8proc_encode_char(utf8proc_tolower(cp), buf);
    out.append(reinterpret_cast<const char*>(buf), static_cast<size_t>(m));
    i += len;
  }
  std::free(nfc);
  return out;
}

std::vector<Grapheme> SegmentText(std::string_view utf8) {
  std::vector<Grapheme> out;
  const auto* bytes = reinterpret_cast<const utf8proc_uint8_t*>(utf8.data());
  const auto size = static_cast<utf8proc_ssize_t>(utf8.size());
  utf8proc_ssize_t i = 0;
  utf8proc_int32_t previous = -1;
  utf8proc_int32_t state = 0;
  while (i < size) {
    utf8proc_int32_t cp = 0;
    const utf8proc_ssize_t len = utf8proc_iterate(bytes + i, size - i, &cp);
    if (len <= 0) {
      out.push_back({static_cast<size_t>(i), 1, GraphemeKind::kInvalid, {}});
      previous = -1;
      state = 0;
      ++i;
      continue;
    }
    const bool extends = previous >= 0 && !out.empty() &&
                         out.back().kind != GraphemeKind::kInvalid &&
                         !utf8proc_grapheme_break_stateful(previous, cp, &state);
    if (extends) {
      out.back().length += static_cast<size_t>(len);
    } else {
      out.push_back({static_cast<size_t>(i), static_cast<size_t>(len), Classify(cp), {}});
    }
    previous = cp;
    i += len;
  }
  for (Grapheme& g : out) {
    if (g.kind != GraphemeKind::kInvalid) {
      g.folded = Fold(utf8.substr(g.offset, g.length));
    }
  }
  return out;
}

}  // namespace dactyl::internal
