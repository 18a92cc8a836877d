// SPDX-License-Identifier: MIT
#include "dactyl/app/pose_renderer.h"

#include <epoxy/gl.h>

#include <string>

#include "dactyl/model/forward_kinematics.h"

namespace dactyl::app {

Problems PoseRenderer::Create(int width, int height, int samples) {
  Problems problems = target_.Create(width, height, samples);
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
                                      const Skin* skin, int width, int height) {
  Result<std::unique_ptr<gl::HeadlessContext>> context = gl::HeadlessContext::Create();
  if (!context.ok()) return context.problems;
  context_ = std::move(*context.value);
  Problems problems = renderer_.Init(model, meshes, skin);
  if (problems.HasErrors()) return problems;
  model_ = &model;
  return poses_.Create(width, height, 8);
}

}  // namespace dactyl::app
