// SPDX-License-Identifier: MIT
// RGBA images: PNG files, comparison (for golden-image tests) and blitting
// (for contact sheets). No GL.
#ifndef DACTYL_GL_IMAGE_H_
#define DACTYL_GL_IMAGE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "dactyl/problem.h"

namespace dactyl::gl {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // Rows top to bottom, 4 bytes a pixel.

  Image() = default;
  Image(int w, int h, uint32_t fill_rgba = 0xffffffff);
  uint8_t* Pixel(int x, int y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const uint8_t* Pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// The most pixels an image read may have (a 100-megapixel photo: 400 MB
// decoded); a larger one is refused before it is decoded.
inline constexpr int64_t kMaxImagePixels = 100'000'000;

// Writes a PNG atomically (temporary file, then rename).
Problems WritePng(const std::string& path, const Image& image);
// Reads a PNG or JPEG (any format stb_image reads); an error naming the
// path when it cannot, or when it has more than kMaxImagePixels.
Result<Image> ReadImage(const std::string& path);
inline Result<Image> ReadPng(const std::string& path) { return ReadImage(path); }

// `image` shrunk (averaging boxes of pixels) so that neither side exceeds
// `max_side`, its aspect kept; a copy when it already fits.
Image Downscaled(const Image& image, int max_side);

struct ImageDifference {
  bool same_size = false;
  int max_channel_difference = 0;  // 0..255 over all pixels and channels.
  int64_t differing_pixels = 0;    // Pixels with any channel over tolerance.
  double differing_fraction = 0;
};

// Compares two images pixel by pixel; a pixel differs when any channel
// differs by more than `tolerance`.
ImageDifference CompareImages(const Image& a, const Image& b, int tolerance);

// Copies `src` into `dst` with its top-left corner at (x, y), clipped.
void Blit(const Image& src, int x, int y, Image* dst);

// The fraction of pixels that differ from the top-left pixel by more than
// `tolerance` in some channel: 0 for a blank image.
double NonBackgroundFraction(const Image& image, int tolerance);

}  // namespace dactyl::gl

#endif  // DACTYL_GL_IMAGE_H_
