// SPDX-License-Identifier: MIT
// Animated GIF files through giflib. The palette comes from the first frame
// (the hand and the background change little from frame to frame) and every
// frame is mapped onto it. Written to a temporary file and renamed at
// Finish, so a failed or interrupted export never leaves a half file.
#ifndef DACTYL_GL_GIF_WRITER_H_
#define DACTYL_GL_GIF_WRITER_H_

#include <memory>
#include <string>

#include "dactyl/gl/frame_writer.h"
#include "dactyl/gl/image.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

class GifWriter : public FrameWriter {
 public:
  GifWriter();
  ~GifWriter() override;  // Discards the file when Finish was not called.
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // Starts `path`; frames are width x height and shown `delay_cs`
  // hundredths of a second each; the animation loops forever.
  Problems Open(const std::string& path, int width, int height, int delay_cs);
  Problems AddFrame(const Image& frame) override;
  Problems Finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_GIF_WRITER_H_
