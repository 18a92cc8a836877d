// SPDX-License-Identifier: MIT
// Splitting UTF-8 text into grapheme clusters, each classified for the
// speller and folded for case-insensitive matching.
#ifndef DACTYL_SRC_MOTION_TEXT_SEGMENTS_H_
#define DACTYL_SRC_MOTION_TEXT_SEGMENTS_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dactyl::internal {

enum class GraphemeKind {
  kOther,         // A letter, digit or symbol: may match an alphabet letter.
  kSpace,         // White space, line breaks and control characters.
  kSentenceStop,  // . ! ? and the like.
  kClauseStop,    // , ; : and other punctuation that pauses.
  kInvalid,       // A byte that is not valid UTF-8.
};

struct Grapheme {
  size_t offset = 0;  // Byte range in the text.
  size_t length = 0;
  GraphemeKind kind = GraphemeKind::kOther;
  std::string folded;  // NFC, lower case (empty for kInvalid).
};

std::vector<Grapheme> SegmentText(std::string_view utf8);

// NFC, then simple lower-casing of each code point. Invalid UTF-8 comes
// back unchanged.
std::string Fold(std::string_view utf8);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_MOTION_TEXT_SEGMENTS_H_
