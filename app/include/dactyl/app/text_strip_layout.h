// SPDX-License-Identifier: MIT
// The letter strip's layout and colours, without a toolkit: the text split
// into letters, skipped characters and the rest, where each piece sits and
// how far a long text scrolls to keep the current letter in the middle.
// The ImGui strip (text_strip.h) and the strip drawn into exported frames
// (strip_image.h) both draw from it, so the two look the same.
#ifndef DACTYL_APP_TEXT_STRIP_LAYOUT_H_
#define DACTYL_APP_TEXT_STRIP_LAYOUT_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dactyl/motion/speller.h"

namespace dactyl::app {

enum class StripPieceKind { kLetter, kSkipped, kOther };

struct StripPiece {
  size_t begin = 0, end = 0;  // Byte range in the text.
  StripPieceKind kind = StripPieceKind::kOther;
  int letter = -1;  // Index into spelled.timeline.letters (kLetter).
};

// Colours (0xRRGGBBAA) of the strip.
inline constexpr uint32_t kStripText = 0x282c34ff;
inline constexpr uint32_t kStripSpelled = 0x6e7480ff;  // Letters before the current one.
inline constexpr uint32_t kStripSkipped = 0x96969bff;  // Struck through.
inline constexpr uint32_t kStripCurrentBox = 0xffc43cff;
inline constexpr uint32_t kStripCurrentText = 0x141418ff;
inline constexpr uint32_t kStripBackground = 0xf0f0f2ff;  // Behind it in exported frames.

// The pieces of `text`, in order, covering it whole.
std::vector<StripPiece> StripPieces(const std::string& text, const SpellResult& spelled);

struct StripLayout {
  std::vector<StripPiece> pieces;
  std::vector<float> x;  // pieces.size() + 1 edges, before scrolling.
  float scroll = 0;      // Subtract from x to draw.
};

// Measures the width of the bytes [begin, end) in the font drawn with.
using MeasureText = std::function<float(const char* begin, const char* end)>;

// Lays `text` out in `width` pixels with `current` (a letter index or -1)
// scrolled into the middle when the text is wider than that.
StripLayout LayOutStrip(const std::string& text, const SpellResult& spelled, int current,
                        float width, const MeasureText& measure);

// The colour a piece's text is drawn in when `current` is the hand's letter.
uint32_t StripPieceColor(const StripPiece& piece, int current);

}  // namespace dactyl::app

#endif  // DACTYL_APP_TEXT_STRIP_LAYOUT_H_
