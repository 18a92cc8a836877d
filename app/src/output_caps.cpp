// SPDX-License-Identifier: MIT
#include "dactyl/app/output_caps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dactyl::app {

double FrameCount(double duration, int fps) { return std::ceil(duration * fps) + 1; }

double VideoFrameCount(double duration, int fps) {
  return std::max(1.0, FrameCount(duration, fps) - 1);
}

bool CheckFrameCount(const std::string& flag, double duration, int fps, const char* unit) {
  const double count = FrameCount(duration, fps);
  if (count <= kMaxFrames) return true;  // False for NaN too.
  if (!std::isfinite(count)) {
    std::fprintf(stderr, "dactyl: %s: the spelled text's duration is not a finite number\n",
                 flag.c_str());
  } else {
    std::fprintf(stderr,
                 "dactyl: %s: the text takes %.1f s: %.0f %s at %d fps; the limit is %d "
                 "(more takes hours and gigabytes): spell a shorter text, or lower --fps\n",
                 flag.c_str(), duration, count, unit, fps, kMaxFrames);
  }
  return false;
}

bool CheckSheetPixels(int64_t width, int64_t height, int letters, int cell) {
  if (width * height <= kMaxSheetPixels) return true;
  std::fprintf(stderr,
               "dactyl: --contact-sheet: %lldx%lld pixels for %d letters in cells of %d "
               "pixels; the limit is %lld Mpixels: use a smaller --size\n",
               static_cast<long long>(width), static_cast<long long>(height), letters, cell,
               static_cast<long long>(kMaxSheetPixels >> 20));
  return false;
}

}  // namespace dactyl::app
