// SPDX-License-Identifier: MIT
// Video files through FFmpeg's libraries: H.264 in MP4 (.mp4, for slides
// and the web; the index at the front, so it starts playing before it has
// loaded) or VP9 in WebM (.webm), 4:2:0, at a constant frame rate. The RGBA
// frames are converted with BT.601 limited-range colours, tagged so in the
// stream. Written to a temporary file beside the target and renamed at
// Finish: a failed, full-disk or interrupted export leaves no part of a
// file under the target's name.
#ifndef DACTYL_GL_VIDEO_WRITER_H_
#define DACTYL_GL_VIDEO_WRITER_H_

#include <memory>
#include <optional>
#include <string>

#include "dactyl/gl/frame_writer.h"
#include "dactyl/gl/image.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

enum class VideoCodec { kH264, kVp9 };

// The codec a file's name asks for: .mp4 -> H.264, .webm -> VP9 (any case);
// none for any other name.
std::optional<VideoCodec> VideoCodecFor(const std::string& path);
// "H.264" or "VP9".
const char* VideoCodecName(VideoCodec codec);

class VideoWriter : public FrameWriter {
 public:
  VideoWriter();
  ~VideoWriter() override;  // Discards the file when Finish was not called.
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Starts `path` (its extension picks the codec): frames of width x
  // height pixels (both even, as 4:2:0 needs, 16..8192) at `fps` frames a
  // second (1..120). Problems name the path: an unknown extension, an odd
  // size, a codec missing from this FFmpeg, an unwritable folder.
  Problems Open(const std::string& path, int width, int height, int fps);
  Problems AddFrame(const Image& frame) override;
  Problems Finish() override;

  int frames() const;  // Frames added so far.

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_VIDEO_WRITER_H_
