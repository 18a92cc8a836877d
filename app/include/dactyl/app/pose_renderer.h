// SPDX-License-Identifier: MIT
// Poses of one hand drawn into an offscreen image: the CLI's render
// command (in a headless context of its own) and the editor's GIF export
// (in its window's context, with its renderer) draw frames the same way.
#ifndef DACTYL_APP_POSE_RENDERER_H_
#define DACTYL_APP_POSE_RENDERER_H_

#include <memory>
#include <vector>

#include "dactyl/gl/camera.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/image.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/skin.h"
#include "dactyl/model/transform.h"
#include "dactyl/problem.h"

namespace dactyl::app {

class PoseRenderer {
 public:
  // A width x height target with `samples` samples a pixel, in the current
  // GL context; an error naming what failed when it cannot be made.
  Problems Create(int width, int height, int samples);
  // `pose` of `model` forward-kinematics'd and drawn by `renderer` (set up
  // for `model` in the same context); framebuffer 0 is bound afterwards.
  gl::Image Render(const HandModel& model, gl::HandRenderer& renderer, const Phase& pose,
                   const gl::Camera& camera, const gl::RenderOptions& options);
  // Frees the target (Create makes a new one).
  void Release();

 private:
  gl::OffscreenTarget target_;
  std::vector<Transform> nodes_;
};

// A PoseRenderer with everything it needs and no display: an EGL context
// of its own and the hand's renderer (for the CLI).
class HeadlessPoseRenderer {
 public:
  // `skin` (may be null: the segments only) must outlive the renderer's
  // Init, which uploads it.
  Problems Create(const HandModel& model, const std::vector<Mesh>& meshes, const Skin* skin,
                  int width, int height);
  gl::Image Render(const Phase& pose, const gl::Camera& camera, const gl::RenderOptions& options) {
    return poses_.Render(*model_, renderer_, pose, camera, options);
  }

 private:
  std::unique_ptr<gl::HeadlessContext> context_;  // First made, last gone.
  const HandModel* model_ = nullptr;
  gl::HandRenderer renderer_;
  PoseRenderer poses_;
};

}  // namespace dactyl::app

#endif  // DACTYL_APP_POSE_RENDERER_H_
