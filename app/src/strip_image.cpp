// SPDX-License-Identifier: MIT
#include "dactyl/app/strip_image.h"

#include <algorithm>
#include <cmath>

#include "dactyl/app/text_strip_layout.h"

namespace dactyl::app {
namespace {

void FillRect(int x0, int y0, int x1, int y1, uint32_t rgba, gl::Image* image) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image->width);
  y1 = std::min(y1, image->height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      uint8_t* p = image->Pixel(x, y);
      p[0] = uint8_t(rgba >> 24);
      p[1] = uint8_t(rgba >> 16);
      p[2] = uint8_t(rgba >> 8);
      p[3] = 255;
    }
  }
}

}  // namespace

StripBand::StripBand(const gl::TextRasterizer& font, const std::string& text,
                     const SpellResult& spelled, int frame_width, int frame_height)
    : font_(&font),
      text_(&text),
      spelled_(&spelled),
      frame_width_(frame_width),
      frame_height_(frame_height),
      height_(std::min(frame_height / 2, std::max(20, int(std::lround(frame_height * 0.1))))),
      text_height_(height_ * 0.62f) {}

gl::Image StripBand::Compose(const gl::Image& hand, int current) const {
  gl::Image frame(frame_width_, frame_height_, kStripBackground);
  gl::Blit(hand, 0, height_, &frame);
  const int pad = std::max(4, height_ / 6);
  const StripLayout layout =
      LayOutStrip(*text_, *spelled_, current, float(frame_width_ - 2 * pad),
                  [this](const char* b, const char* e) {
                    return float(font_->Measure(std::string_view(b, size_t(e - b)), text_height_));
                  });
  const int top = (height_ - int(text_height_)) / 2;
  for (size_t i = 0; i < layout.pieces.size(); ++i) {
    const StripPiece& p = layout.pieces[i];
    const int x0 = pad + int(std::lround(layout.x[i] - layout.scroll));
    const int x1 = pad + int(std::lround(layout.x[i + 1] - layout.scroll));
    if (x1 < 0 || x0 > frame_width_) continue;
    if (p.kind == StripPieceKind::kLetter && p.letter == current) {
      FillRect(x0 - 3, top - 2, x1 + 2, top + int(text_height_) + 2, kStripCurrentBox, &frame);
    }
    const uint32_t color = StripPieceColor(p, current);
    font_->Draw(std::string_view(text_->data() + p.begin, p.end - p.begin), x0, top, text_height_,
                color, &frame);
    if (p.kind == StripPieceKind::kSkipped) {
      const int mid = top + int(text_height_ * 0.55f);
      FillRect(x0, mid, x1, mid + std::max(1, height_ / 30), color, &frame);
    }
  }
  // The band ends in a thin line, as the player's window does.
  FillRect(0, height_ - 1, frame_width_, height_, 0xc8c8ccff, &frame);
  return frame;
}

}  // namespace dactyl::app
