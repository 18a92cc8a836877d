// SPDX-License-Identifier: MIT
#include "dactyl/app/text_input.h"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "dactyl/io/file_util.h"
#include "dactyl/problem.h"

namespace dactyl::app {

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

std::string ShownSkippedText(const std::string& text, size_t offset, size_t length,
                             bool invalid_utf8) {
  if (invalid_utf8) return "\\x??";
  constexpr size_t kShown = 32;
  const std::string_view stretch = std::string_view(text).substr(offset, length);
  size_t end = std::min(stretch.size(), kShown);
  while (end < stretch.size() && (static_cast<unsigned char>(stretch[end]) & 0xC0) == 0x80) {
    --end;  // Back to a character's first byte.
  }
  std::string shown;
  for (size_t i = 0; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(stretch[i]);
    if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      shown += hex;
    } else {
      shown += stretch[i];
    }
  }
  if (end < stretch.size()) shown += "... (" + std::to_string(stretch.size()) + " bytes)";
  return shown;
}

std::string SkippedTextLine(const std::string& text, const SkippedText& skipped) {
  const char* why = "";
  switch (skipped.reason) {
    case SkippedText::Reason::kNotInAlphabet:
      why = "not in the alphabet";
      break;
    case SkippedText::Reason::kLetterNotLoaded:
      why = "letter failed to load";
      break;
    case SkippedText::Reason::kInvalidUtf8:
      why = "invalid UTF-8";
      break;
  }
  return "skipped '" +
         ShownSkippedText(text, skipped.offset, skipped.length,
                          skipped.reason == SkippedText::Reason::kInvalidUtf8) +
         "' at byte " + std::to_string(skipped.offset) + ": " + why;
}

}  // namespace dactyl::app
