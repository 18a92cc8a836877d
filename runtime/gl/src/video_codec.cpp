// SPDX-License-Identifier: MIT
// The codec a video file's name asks for, with or without FFmpeg in the
// build (video_writer.cpp, video_writer_none.cpp).
#include <cctype>
#include <cstring>

#include "dactyl/gl/video_writer.h"

namespace dactyl::gl {
namespace {

bool EndsWith(const std::string& path, const char* suffix) {
  const size_t n = std::strlen(suffix);
  if (path.size() < n) return false;
  for (size_t i = 0; i < n; ++i) {
    if (std::tolower(static_cast<unsigned char>(path[path.size() - n + i])) != suffix[i]) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<VideoCodec> VideoCodecFor(const std::string& path) {
  if (EndsWith(path, ".mp4")) return VideoCodec::kH264;
  if (EndsWith(path, ".webm")) return VideoCodec::kVp9;
  return std::nullopt;
}

const char* VideoCodecName(VideoCodec codec) {
  return codec == VideoCodec::kH264 ? "H.264" : "VP9";
}

}  // namespace dactyl::gl
