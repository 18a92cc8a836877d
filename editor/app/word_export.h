// SPDX-License-Identifier: MIT
// Exporting the word preview: as glTF (at once) or as an animated GIF or a
// video, rendered a few frames per editor frame into an offscreen target so the
// window stays responsive and shows the progress. Needs the editor's GL
// context current (EditorApp calls Step from DrawViewport).
#ifndef DACTYL_EDITOR_APP_WORD_EXPORT_H_
#define DACTYL_EDITOR_APP_WORD_EXPORT_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/app/output_caps.h"
#include "dactyl/app/pose_renderer.h"
#include "dactyl/app/strip_image.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/frame_writer.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/text_raster.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/speller.h"
#include "dactyl/motion/timeline.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

// Writes the spelled `timeline` of `text` as .glb or .gltf: the skinned
// hand when `skin` is given (the default, as dactyl export's), else the
// segment `meshes`.
Problems ExportWordGltf(const std::string& path, const HandModel& model, const Skin* skin,
                        const std::vector<Mesh>& meshes, const Timeline& timeline,
                        const std::string& text, bool left);

// The most frames a GIF or video export writes: the command line's cap.
inline constexpr int kMaxExportFrames = app::kMaxFrames;

// How a frame export looks and runs.
struct FrameExportOptions {
  int width = 360, height = 360;  // Pixels of a frame (even for a video).
  int fps = 25;
  bool strip = false;     // The letter strip across the top, as the player shows it.
  std::string font_path;  // For the strip (gl::FindDefaultFont).
  gl::Camera camera;
  gl::RenderOptions look;  // The left hand, the segments.
};

// The extensions a frame export writes: .gif, .mp4 (H.264), .webm (VP9).
bool NamesAFrameExport(const std::string& path);

// An animated GIF or a video of the word preview, by the file's name, as
// dactyl render --gif and --video write them (the same frame counts).
class FrameExport {
 public:
  // Starts writing `path`: the `spelled` timeline of `text`. Problems (an
  // unknown extension, an unwritable path, a word too long) end it at once.
  Problems Start(const std::string& path, const std::string& text, const SpellResult& spelled,
                 const FrameExportOptions& options);
  // Renders and adds up to `frames` frames with `renderer`; at the last
  // one finishes the file. Leaves framebuffer 0 bound.
  Problems Step(const HandModel& model, gl::HandRenderer& renderer, int frames);
  void Cancel();  // Discards the unfinished file.

  bool running() const { return writer_ != nullptr; }
  bool video() const { return video_; }
  float progress() const { return total_ > 0 ? float(done_) / total_ : 0; }
  int done() const { return done_; }
  int total() const { return total_; }
  const std::string& path() const { return path_; }

 private:
  std::unique_ptr<gl::FrameWriter> writer_;
  app::PoseRenderer frames_;
  std::string text_;
  SpellResult spelled_;
  gl::TextRasterizer font_;
  std::optional<app::StripBand> band_;  // Points into text_, spelled_ and font_.
  FrameExportOptions options_;
  std::string path_;
  bool video_ = false;
  int done_ = 0, total_ = 0;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_APP_WORD_EXPORT_H_
