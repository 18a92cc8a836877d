// SPDX-License-Identifier: MIT
// The viewport: the space the panels leave in the middle of the window,
// where the hand is drawn (after ImGui's frame, straight into the default
// framebuffer) with a caption saying what plays, and the mouse turns, pans
// and zooms the camera. What plays is the preview's (editor/core
// preview.h); a running GIF export renders its frames here too.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/model/forward_kinematics.h"
#include "panels.h"

namespace dactyl::editor {

void EditorApp::DrawViewportCaption() {
  const std::string caption = preview_.Caption(doc(), state_);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 at(viewport_.x + 10, viewport_.y + 8);
  const ImVec2 size = ImGui::CalcTextSize(caption.c_str());
  draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                      IM_COL32(255, 255, 255, 190), 3);
  draw->AddText(at, IM_COL32(30, 32, 36, 255), caption.c_str());
}

void EditorApp::ViewportMouse(const app::MouseFrame& mouse) {
  const Rect& v = viewport_;
  const bool inside =
      mouse.x >= v.x && mouse.x < v.x + v.w && mouse.y >= v.y && mouse.y < v.y + v.h;
  camera_mouse_.Apply(mouse, inside && !ImGui::GetIO().WantCaptureMouse, v.h, &camera_);
}

void EditorApp::DrawViewport(int fb_width, int fb_height) {
  if (gif_.running()) {
    const std::string path = gif_.path();
    const int total = gif_.total();
    const Problems p = gif_.Step(model_, *renderer_, 3);
    if (p.HasErrors()) {
      status_ = "GIF not written: " + p[0].ToString();
    } else if (!gif_.running()) {
      status_ = "Exported " + path + " (" + std::to_string(total) + " frames)";
    }
    if (p.HasErrors() || !gif_.running()) {
      std::printf("%s\n", status_.c_str());
      std::fflush(stdout);
    }
  }
  Phase pose;
  const Workspace shown = preview_.SamplePose(doc(), state_, &pose);
  ComputeForwardKinematics(model_, pose, nodes_.data(), model_.node_count());
  renderer_->ClearTints();
  if (state_.hovered_dof >= 0 && shown == Workspace::kLetter) {
    for (int i = 0; i < model_.node_count(); ++i) {
      for (const Channel& c : model_.nodes()[i].channels) {
        if (c.dof == state_.hovered_dof) renderer_->SetTint(i, {0.2f, 0.55f, 1.f, 0.6f});
      }
    }
  }
  // Parts passing through each other are red, whatever is playing.
  review().collisions().Check(nodes_.data(), kDefaultCollisionTolerance, &contacts_);
  for (const Contact& c : contacts_) {
    for (int capsule : {c.capsule_a, c.capsule_b}) {
      renderer_->SetTint(review().collisions().capsules()[capsule].node,
                         {0.95f, 0.12f, 0.08f, 0.75f});
    }
  }
  // The viewport in framebuffer pixels, GL's bottom-left origin.
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const int x = int(viewport_.x * scale.x);
  const int w = int(viewport_.w * scale.x);
  const int h = int(viewport_.h * scale.y);
  const int y = fb_height - int((viewport_.y + viewport_.h) * scale.y);
  if (w <= 0 || h <= 0 || x + w > fb_width) return;
  gl::RenderOptions options;
  options.skeleton = options.joint_axes = state_.skeleton;
  options.mirror = state_.left_hand;
  options.segments = state_.segments;
  renderer_->DrawInto(nodes_.data(), camera_, x, y, w, h, options);
  const Letter* letter = doc().FindLetter(state_.letter);
  const bool still = shown == Workspace::kLetter && !state_.playing && state_.time <= 0;
  if (state_.ghosts && still && letter != nullptr && letter->loaded) {
    renderer_->ClearTints();
    gl::RenderOptions ghost;
    ghost.opacity = 0.3f;
    ghost.mirror = state_.left_hand;
    ghost.segments = state_.segments;
    for (int p : {state_.phase - 1, state_.phase + 1}) {
      if (p < 0 || p >= static_cast<int>(letter->gesture.phases.size())) continue;
      ComputeForwardKinematics(model_, letter->gesture.phases[p], nodes_.data(),
                               model_.node_count());
      renderer_->DrawInto(nodes_.data(), camera_, x, y, w, h, ghost);
    }
  }
}

}  // namespace dactyl::editor
