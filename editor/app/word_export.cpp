// SPDX-License-Identifier: MIT
#include "word_export.h"

#include <cmath>
#include <cstdio>

#include "dactyl/export/gltf_export.h"
#include "dactyl/gl/gif_writer.h"
#include "dactyl/gl/video_writer.h"
#include "dactyl/io/file_util.h"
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

bool NamesAFrameExport(const std::string& path) {
  return gl::VideoCodecFor(path) || HasExtension(path, ".gif");
}

Problems FrameExport::Start(const std::string& path, const std::string& text,
                            const SpellResult& spelled, const FrameExportOptions& options) {
  Cancel();
  Problems problems;
  const Timeline& timeline = spelled.timeline;
  if (timeline.letters.empty()) {
    problems.AddError(path, 0, "nothing to export: the word preview spells no letter");
    return problems;
  }
  if (!NamesAFrameExport(path)) {
    problems.AddError(path, 0, "the file name must end in .gif, .mp4 or .webm");
    return problems;
  }
  const bool video = gl::VideoCodecFor(path).has_value();
  // Checked before anything is opened: a word lasting 1e10 s must not
  // become a 1-frame file, nor a frame count that overflows. The CLI's rules.
  const double frames = video ? app::VideoFrameCount(timeline.Duration(), options.fps)
                              : app::FrameCount(timeline.Duration(), options.fps);
  if (!std::isfinite(frames) || frames > kMaxExportFrames) {
    char message[160];
    std::snprintf(message, sizeof message,
                  "the word lasts %.0f s: more than the %d frames an export may hold at %d fps",
                  double(timeline.Duration()), kMaxExportFrames, options.fps);
    problems.AddError(path, 0, message);
    return problems;
  }
  text_ = text;
  spelled_ = spelled;
  int hand_height = options.height;
  if (options.strip) {
    const Problems font = options.font_path.empty() ? Problems() : font_.Load(options.font_path);
    if (options.font_path.empty() || font.HasErrors()) {
      problems.AddError(path, 0, "no font for the letter strip (install fonts-dejavu-core)");
      return problems;
    }
    band_.emplace(font_, text_, spelled_, options.width, options.height);
    hand_height = band_->hand_height();
  }
  for (const Problem& p : frames_.Create(options.width, hand_height, 4)) {
    problems.AddError(path, 0, "cannot render the frames: " + p.message);
  }
  if (problems.HasErrors()) return problems;
  std::unique_ptr<gl::FrameWriter> writer;
  if (video) {
    auto v = std::make_unique<gl::VideoWriter>();
    problems = v->Open(path, options.width, options.height, options.fps);
    writer = std::move(v);
  } else {
    auto gif = std::make_unique<gl::GifWriter>();
    problems = gif->Open(path, options.width, options.height,
                         static_cast<int>(std::lround(100.0 / options.fps)));
    writer = std::move(gif);
  }
  if (problems.HasErrors()) {
    Cancel();
    return problems;
  }
  writer_ = std::move(writer);
  options_ = options;
  path_ = path;
  video_ = video;
  done_ = 0;
  total_ = static_cast<int>(frames);
  return problems;
}

Problems FrameExport::Step(const HandModel& model, gl::HandRenderer& renderer, int frames) {
  Problems problems;
  if (!writer_) return problems;
  Phase pose;
  for (int i = 0; i < frames && done_ < total_; ++i, ++done_) {
    const TimelineSample sample =
        SampleTimeline(spelled_.timeline, static_cast<float>(done_) / options_.fps, &pose);
    const gl::Image& hand = frames_.Render(model, renderer, pose, options_.camera, options_.look);
    problems.Append(writer_->AddFrame(band_ ? band_->Compose(hand, sample.letter) : hand));
    if (problems.HasErrors()) break;
  }
  if (problems.HasErrors()) {
    Cancel();
  } else if (done_ >= total_) {
    problems.Append(writer_->Finish());
    writer_.reset();
    Cancel();
  }
  return problems;
}

void FrameExport::Cancel() {
  writer_.reset();  // Its destructor discards the unfinished file.
  frames_.Release();
  band_.reset();
  done_ = total_ = 0;
}

}  // namespace dactyl::editor
