// SPDX-License-Identifier: MIT
// The video writer of a build without FFmpeg (DACTYL_VIDEO=OFF, the Windows
// build): every video refuses to start, saying why.
#include "dactyl/gl/video_writer.h"

namespace dactyl::gl {

struct VideoWriter::State {};

VideoWriter::VideoWriter() = default;
VideoWriter::~VideoWriter() = default;

int VideoWriter::frames() const { return 0; }

Problems VideoWriter::Open(const std::string& path, int /*width*/, int /*height*/, int /*fps*/) {
  Problems problems;
  problems.AddError(path, 0,
                    "this build has no video export (built without FFmpeg, DACTYL_VIDEO=OFF); "
                    "export a GIF or PNG frames instead");
  return problems;
}

Problems VideoWriter::AddFrame(const Image& /*frame*/) { return {}; }

Problems VideoWriter::Finish() { return {}; }

}  // namespace dactyl::gl
