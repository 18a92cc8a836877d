// SPDX-License-Identifier: MIT
// Exporting the word preview: as glTF (at once) or as an animated GIF,
// rendered a few frames per editor frame into an offscreen target so the
// window stays responsive and shows the progress. Needs the editor's GL
// context current (EditorApp calls Step from DrawViewport).
#ifndef DACTYL_EDITOR_APP_WORD_EXPORT_H_
#define DACTYL_EDITOR_APP_WORD_EXPORT_H_

#include <memory>
#include <string>
#include <vector>

#include "dactyl/app/output_caps.h"
#include "dactyl/app/pose_renderer.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/gif_writer.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/timeline.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

// Writes the spelled `timeline` of `text` as .glb or .gltf: the skinned
// hand when `skin` is given (the default, as dactyl export's), else the
// segment `meshes`.
Problems ExportWordGltf(const std::string& path, const HandModel& model, const Skin* skin,
                        const std::vector<Mesh>& meshes, const Timeline& timeline,
                        const std::string& text, bool left);

// The most frames a GIF export writes: the command line's cap.
inline constexpr int kMaxGifFrames = app::kMaxFrames;

class GifExport {
 public:
  // Starts writing `path`: `timeline` at `fps`, `size` pixels square, seen
  // by `camera`, drawn as `look` says (the left hand, the segments).
  // Problems (an unwritable path) end it at once.
  Problems Start(const std::string& path, const Timeline& timeline, int size, int fps,
                 const gl::Camera& camera, const gl::RenderOptions& look);
  // Renders and adds up to `frames` frames with `renderer`; at the last
  // one finishes the file. Leaves framebuffer 0 bound.
  Problems Step(const HandModel& model, gl::HandRenderer& renderer, int frames);
  void Cancel();  // Discards the unfinished file.

  bool running() const { return writer_ != nullptr; }
  float progress() const { return total_ > 0 ? float(done_) / total_ : 0; }
  int done() const { return done_; }
  int total() const { return total_; }
  const std::string& path() const { return path_; }

 private:
  std::unique_ptr<gl::GifWriter> writer_;
  app::PoseRenderer frames_;
  Timeline timeline_;
  gl::Camera camera_;
  std::string path_;
  gl::RenderOptions look_;
  int fps_ = 25, done_ = 0, total_ = 0;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_APP_WORD_EXPORT_H_
