// SPDX-License-Identifier: MIT
#include "dactyl/gl/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>

#include "dactyl/io/file_util.h"

namespace dactyl::gl {

Image::Image(int w, int h, uint32_t fill) : width(w), height(h) {
  rgba.resize(size_t(w) * h * 4);
  const uint8_t c[4] = {uint8_t(fill >> 24), uint8_t(fill >> 16), uint8_t(fill >> 8),
                        uint8_t(fill)};
  for (size_t i = 0; i < rgba.size(); i += 4) std::copy(c, c + 4, &rgba[i]);
}

Problems WritePng(const std::string& path, const Image& image) {
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<char*>(data), size);
  };
  if (image.width <= 0 || image.height <= 0 ||
      !stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    Problems problems;
    problems.AddError(path, 0, "cannot encode the PNG image");
    return problems;
  }
  return WriteFileAtomic(path, bytes);
}

Result<Image> ReadImage(const std::string& path) {
  Result<Image> result;
  std::string bytes;
  if (!ReadFile(path, &bytes, &result.problems)) return result;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const int size = static_cast<int>(bytes.size());
  int w = 0, h = 0, channels = 0;
  if (stbi_info_from_memory(data, size, &w, &h, &channels) && int64_t(w) * h > kMaxImagePixels) {
    result.problems.AddError(path, 0,
                             "the image is " + std::to_string(w) + "x" + std::to_string(h) +
                                 " pixels; at most 100 megapixels are read");
    return result;
  }
  unsigned char* pixels = stbi_load_from_memory(data, size, &w, &h, &channels, 4);
  if (pixels == nullptr) {
    result.problems.AddError(path, 0,
                             std::string("not a readable image: ") + stbi_failure_reason());
    return result;
  }
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(pixels, pixels + size_t(w) * h * 4);
  stbi_image_free(pixels);
  result.value = std::move(image);
  return result;
}

Image Downscaled(const Image& image, int max_side) {
  const int longer = std::max(image.width, image.height);
  if (longer <= max_side || max_side <= 0) return image;
  const double f = double(longer) / max_side;
  Image out(std::max(1, int(image.width / f)), std::max(1, int(image.height / f)));
  for (int y = 0; y < out.height; ++y) {
    const int y0 = int(y * f), y1 = std::max(y0 + 1, std::min(image.height, int((y + 1) * f)));
    for (int x = 0; x < out.width; ++x) {
      const int x0 = int(x * f), x1 = std::max(x0 + 1, std::min(image.width, int((x + 1) * f)));
      uint32_t sum[4] = {0, 0, 0, 0};
      for (int sy = y0; sy < y1; ++sy) {
        for (int sx = x0; sx < x1; ++sx) {
          for (int c = 0; c < 4; ++c) sum[c] += image.Pixel(sx, sy)[c];
        }
      }
      const uint32_t n = uint32_t(y1 - y0) * uint32_t(x1 - x0);
      for (int c = 0; c < 4; ++c) out.Pixel(x, y)[c] = uint8_t((sum[c] + n / 2) / n);
    }
  }
  return out;
}

ImageDifference CompareImages(const Image& a, const Image& b, int tolerance) {
  ImageDifference d;
  d.same_size = a.width == b.width && a.height == b.height;
  if (!d.same_size) return d;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    }
    d.max_channel_difference = std::max(d.max_channel_difference, worst);
    d.differing_pixels += worst > tolerance;
  }
  d.differing_fraction = a.rgba.empty() ? 0 : double(d.differing_pixels) / (a.rgba.size() / 4);
  return d;
}

void Blit(const Image& src, int x, int y, Image* dst) {
  for (int row = 0; row < src.height; ++row) {
    const int ty = y + row;
    if (ty < 0 || ty >= dst->height) continue;
    for (int col = 0; col < src.width; ++col) {
      const int tx = x + col;
      if (tx < 0 || tx >= dst->width) continue;
      std::copy(src.Pixel(col, row), src.Pixel(col, row) + 4, dst->Pixel(tx, ty));
    }
  }
}

double NonBackgroundFraction(const Image& image, int tolerance) {
  if (image.rgba.empty()) return 0;
  const uint8_t* bg = image.Pixel(0, 0);
  int64_t count = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(image.rgba[i + c]) - int(bg[c])) > tolerance) {
        ++count;
        break;
      }
    }
  }
  return double(count) / (image.rgba.size() / 4);
}

}  // namespace dactyl::gl
