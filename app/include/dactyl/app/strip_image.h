// SPDX-License-Identifier: MIT
// The letter strip drawn into exported frames (dactyl render --strip, the
// editor's video and GIF export): a band across the top of the frame, as
// the player shows it across the top of its window, from the same layout
// and colours (text_strip_layout.h), the hand's picture below it.
#ifndef DACTYL_APP_STRIP_IMAGE_H_
#define DACTYL_APP_STRIP_IMAGE_H_

#include <string>

#include "dactyl/gl/image.h"
#include "dactyl/gl/text_raster.h"
#include "dactyl/motion/speller.h"

namespace dactyl::app {

class StripBand {
 public:
  // For frames of `frame_width` x `frame_height` pixels showing `text` as
  // `spelled`; `font` must outlive the band.
  StripBand(const gl::TextRasterizer& font, const std::string& text, const SpellResult& spelled,
            int frame_width, int frame_height);

  int height() const { return height_; }  // Of the band: a tenth of the frame, 20 px at least.
  // The height left below the band for the hand's picture.
  int hand_height() const { return frame_height_ - height_; }

  // The frame: the band, `current` (a letter index or -1) highlighted, on
  // top of `hand` (frame_width x hand_height()).
  gl::Image Compose(const gl::Image& hand, int current) const;

 private:
  const gl::TextRasterizer* font_;
  const std::string* text_;
  const SpellResult* spelled_;
  int frame_width_, frame_height_, height_;
  float text_height_;
};

}  // namespace dactyl::app

#endif  // DACTYL_APP_STRIP_IMAGE_H_
