// SPDX-License-Identifier: MIT
// Where the frames of an animation export go: an animated GIF
// (gif_writer.h) or a video (video_writer.h). Each writes to a temporary
// file beside its target and moves it into place at Finish, so an export
// that fails or is abandoned never leaves a part of a file under the name.
#ifndef DACTYL_GL_FRAME_WRITER_H_
#define DACTYL_GL_FRAME_WRITER_H_

#include "dactyl/gl/image.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

class FrameWriter {
 public:
  virtual ~FrameWriter() = default;  // Discards the file when Finish was not called.
  // Adds the next frame (the size the writer was opened with).
  virtual Problems AddFrame(const Image& frame) = 0;
  // Closes the file and moves it into place.
  virtual Problems Finish() = 0;
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_FRAME_WRITER_H_
