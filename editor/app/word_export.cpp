// SPDX-License-Identifier: MIT
#include "word_export.h"

#include <cmath>
#include <cstdio>

#include "dactyl/export/gltf_export.h"
#include "dactyl/motion/sample.h"

namespace dactyl::editor {

Problems ExportWordGltf(const std::string& path, const HandModel& model, const Skin* skin,
                        const std::vector<Mesh>& meshes, const Timeline& timeline,
                        const std::string& text, bool left) {
  Problems problems;
  if (timeline.letters.empty()) {
    problems.AddError(path, 0, "nothing to export: the word preview spells no letter");
    return problems;
  }
  GltfOptions options;
  options.left = left;
  return WriteGltf(path, skin != nullptr ? BuildSkinnedGltf(model, *skin, timeline, text, options)
                                         : BuildGltf(model, meshes, timeline, text, options));
}

Problems GifExport::Start(const std::string& path, const Timeline& timeline, int size, int fps,
                          const gl::Camera& camera, const gl::RenderOptions& look) {
  Cancel();
  Problems problems;
  if (timeline.letters.empty()) {
    problems.AddError(path, 0, "nothing to export: the word preview spells no letter");
    return problems;
  }
  // Checked before anything is opened: a word lasting 1e10 s must not
  // become a 1-frame GIF, nor a frame count that overflows.
  const double frames = app::FrameCount(timeline.Duration(), fps);  // The CLI's rule.
  if (!std::isfinite(frames) || frames > kMaxGifFrames) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the word lasts %.0f s: more than the %d frames a GIF export may hold at "
                  "%d fps",
                  double(timeline.Duration()), kMaxGifFrames, fps);
    problems.AddError(path, 0, text);
    return problems;
  }
  for (const Problem& p : frames_.Create(size, size, 4)) {
    problems.AddError(path, 0, "cannot render the frames: " + p.message);
  }
  if (problems.HasErrors()) return problems;
  auto writer = std::make_unique<gl::GifWriter>();
  problems = writer->Open(path, size, size, static_cast<int>(std::lround(100.0 / fps)));
  if (problems.HasErrors()) return problems;
  writer_ = std::move(writer);
  timeline_ = timeline;
  camera_ = camera;
  path_ = path;
  look_ = look;
  fps_ = fps;
  done_ = 0;
  total_ = static_cast<int>(frames);
  return problems;
}

Problems GifExport::Step(const HandModel& model, gl::HandRenderer& renderer, int frames) {
  Problems problems;
  if (!writer_) return problems;
  Phase pose;
  for (int i = 0; i < frames && done_ < total_; ++i, ++done_) {
    SampleTimeline(timeline_, static_cast<float>(done_) / fps_, &pose);
    problems.Append(writer_->AddFrame(frames_.Render(model, renderer, pose, camera_, look_)));
    if (problems.HasErrors()) break;
  }
  if (problems.HasErrors()) {
    Cancel();
  } else if (done_ >= total_) {
    problems.Append(writer_->Finish());
    writer_.reset();
    frames_.Release();
  }
  return problems;
}

void GifExport::Cancel() {
  writer_.reset();  // Its destructor discards the unfinished file.
  frames_.Release();
  done_ = total_ = 0;
}

}  // namespace dactyl::editor
