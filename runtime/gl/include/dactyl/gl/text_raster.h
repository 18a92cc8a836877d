// SPDX-License-Identifier: MIT
// Drawing text into an Image on the CPU with stb_truetype (labels of the
// contact sheet and of exported images). UTF-8, any glyph the font has.
#ifndef DACTYL_GL_TEXT_RASTER_H_
#define DACTYL_GL_TEXT_RASTER_H_

#include <memory>
#include <string>
#include <string_view>

#include "dactyl/gl/image.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

class TextRasterizer {
 public:
  TextRasterizer();
  ~TextRasterizer();
  TextRasterizer(const TextRasterizer&) = delete;
  TextRasterizer& operator=(const TextRasterizer&) = delete;

  // Loads a TrueType font; an error (path: what is wrong) when it cannot.
  Problems Load(const std::string& ttf_path);
  // Width in pixels of `text` at `pixel_height`.
  int Measure(std::string_view text, float pixel_height) const;
  // Draws `text` with its top-left corner at (x, y), blended over `image`.
  void Draw(std::string_view text, int x, int y, float pixel_height, uint32_t rgba,
            Image* image) const;

 private:
  struct Font;
  std::unique_ptr<Font> font_;
};

// The DejaVu Sans font of Debian's fonts-dejavu-core (or a copy under
// <data>/assets/fonts), or empty when neither exists.
std::string FindDefaultFont(const std::string& data_dir);

}  // namespace dactyl::gl

#endif  // DACTYL_GL_TEXT_RASTER_H_
