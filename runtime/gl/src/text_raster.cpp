// SPDX-License-Identifier: MIT
#include "dactyl/gl/text_raster.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

namespace dactyl::gl {
namespace {

// Decodes one UTF-8 code point at text[*i], advancing *i; U+FFFD on error.
uint32_t NextCodePoint(std::string_view text, size_t* i) {
  const unsigned char c = text[*i];
  int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
  if (extra < 0 || *i + extra >= text.size()) {
    ++*i;
    return 0xFFFD;
  }
  uint32_t cp = extra == 0 ? c : c & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) {
    const unsigned char d = text[*i + k];
    if ((d & 0xC0) != 0x80) {
      ++*i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (d & 0x3F);
  }
  *i += extra + 1;
  return cp;
}

uint32_t BigEndian(const std::string& d, size_t at, int bytes) {
  uint32_t v = 0;
  for (int k = 0; k < bytes; ++k) v = v << 8 | static_cast<unsigned char>(d[at + k]);
  return v;
}

// Whether `data` starts with a TrueType or OpenType table directory whose
// tables all lie inside it. stb_truetype trusts the file: on anything else
// it reads where the garbage points (a text file made it crash).
bool LooksLikeAFont(const std::string& data) {
  if (data.size() < 12) return false;
  const uint32_t version = BigEndian(data, 0, 4);
  if (version != 0x00010000 && version != 0x74727565 /* true */ &&
      version != 0x4f54544f /* OTTO */) {
    return false;
  }
  const size_t tables = BigEndian(data, 4, 2);
  if (tables == 0 || 12 + tables * 16 > data.size()) return false;
  for (size_t i = 0; i < tables; ++i) {
    const uint64_t offset = BigEndian(data, 12 + i * 16 + 8, 4);
    const uint64_t length = BigEndian(data, 12 + i * 16 + 12, 4);
    if (offset + length > data.size()) return false;
  }
  return true;
}

}  // namespace

struct TextRasterizer::Font {
  std::string data;
  stbtt_fontinfo info;
};

TextRasterizer::TextRasterizer() = default;
TextRasterizer::~TextRasterizer() = default;

Problems TextRasterizer::Load(const std::string& path) {
  auto font = std::make_unique<Font>();
  Problems problems;
  if (!ReadFile(path, &font->data, &problems)) return problems;
  const auto* bytes = reinterpret_cast<const unsigned char*>(font->data.data());
  if (!LooksLikeAFont(font->data) || !stbtt_InitFont(&font->info, bytes, 0)) {
    problems.AddError(path, 0, "not a TrueType font");
    return problems;
  }
  font_ = std::move(font);
  return problems;
}

int TextRasterizer::Measure(std::string_view text, float pixel_height) const {
  if (!font_) return 0;
  const float scale = stbtt_ScaleForPixelHeight(&font_->info, pixel_height);
  float width = 0;
  for (size_t i = 0; i < text.size();) {
    const uint32_t cp = NextCodePoint(text, &i);
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&font_->info, int(cp), &advance, &bearing);
    width += advance * scale;
  }
  return int(std::ceil(width));
}

void TextRasterizer::Draw(std::string_view text, int x, int y, float pixel_height, uint32_t rgba,
                          Image* image) const {
  if (!font_) return;
  const float scale = stbtt_ScaleForPixelHeight(&font_->info, pixel_height);
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&font_->info, &ascent, &descent, &gap);
  const int baseline = y + int(std::round(ascent * scale));
  const float color[3] = {float(rgba >> 24 & 255), float(rgba >> 16 & 255), float(rgba >> 8 & 255)};
  const float alpha = float(rgba & 255) / 255;
  float pen = float(x);
  std::vector<unsigned char> bitmap;
  for (size_t i = 0; i < text.size();) {
    const uint32_t cp = NextCodePoint(text, &i);
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&font_->info, int(cp), &advance, &bearing);
    int x0, y0, x1, y1;
    stbtt_GetCodepointBitmapBox(&font_->info, int(cp), scale, scale, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      bitmap.assign(size_t(w) * h, 0);
      stbtt_MakeCodepointBitmap(&font_->info, bitmap.data(), w, h, w, scale, scale, int(cp));
      const int left = int(std::round(pen)) + x0;
      for (int row = 0; row < h; ++row) {
        const int py = baseline + y0 + row;
        if (py < 0 || py >= image->height) continue;
        for (int col = 0; col < w; ++col) {
          const int px = left + col;
          if (px < 0 || px >= image->width) continue;
          const float a = bitmap[size_t(row) * w + col] / 255.f * alpha;
          uint8_t* p = image->Pixel(px, py);
          for (int c = 0; c < 3; ++c) p[c] = uint8_t(p[c] + (color[c] - p[c]) * a);
        }
      }
    }
    pen += advance * scale;
  }
}

std::string FindDefaultFont(const std::string& data_dir) {
  const std::string candidates[] = {
      JoinPath(data_dir, "assets/fonts/DejaVuSans.ttf"),
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
  };
  for (const std::string& path : candidates) {
    if (StatPath(path).exists) return path;
  }
  return "";
}

}  // namespace dactyl::gl
