// SPDX-License-Identifier: MIT
#include "dactyl/app/pose_renderer.h"

#include <epoxy/gl.h>

#include <string>

#include "dactyl/model/forward_kinematics.h"

namespace dactyl::app {

Problems PoseRenderer::Create(int width, int height, int samples) {
  Problems problems;
  std::string error;
  if (!target_.Create(width, height, samples, &error)) {
    problems.AddError("", 0, "cannot render offscreen: " + error);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return problems;
}

gl::Image PoseRenderer::Render(const HandModel& model, gl::HandRenderer& renderer,
                               const Phase& pose, const gl::Camera& camera,
                               const gl::RenderOptions& options) {
  nodes_.resize(model.node_count());
  ComputeForwardKinematics(model, pose, nodes_.data(), model.node_count());
  target_.Bind();
  renderer.Draw(nodes_.data(), camera, target_.width(), target_.height(), options);
  gl::Image image;
  target_.Read(&image);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

void PoseRenderer::Release() { target_.Release(); }

Problems HeadlessPoseRenderer::Create(const HandModel& model, const std::vector<Mesh>& meshes,
                                      int width, int height) {
  Problems problems;
  std::string error;
  context_ = gl::HeadlessContext::Create(&error);
  if (!context_ || !renderer_.Init(model, meshes, &error)) {
    problems.AddError("", 0, error);
    return problems;
  }
  model_ = &model;
  return poses_.Create(width, height, 8);
}

}  // namespace dactyl::app
