// SPDX-License-Identifier: MIT
// The codec a video file's name asks for, with or without FFmpeg in the
// build (video_writer.cpp, video_writer_none.cpp).
#include "dactyl/gl/video_writer.h"
#include "dactyl/io/file_util.h"

namespace dactyl::gl {

std::optional<VideoCodec> VideoCodecFor(const std::string& path) {
  if (HasExtension(path, ".mp4")) return VideoCodec::kH264;
  if (HasExtension(path, ".webm")) return VideoCodec::kVp9;
  return std::nullopt;
}

const char* VideoCodecName(VideoCodec codec) {
  return codec == VideoCodec::kH264 ? "H.264" : "VP9";
}

}  // namespace dactyl::gl
