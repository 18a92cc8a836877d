// SPDX-License-Identifier: MIT
// The viewport: the space the panels leave in the middle of the window,
// where the hand is drawn (after ImGui's frame, straight into the default
// framebuffer) with a caption saying what plays, and the mouse turns, pans
// and zooms the camera. What plays is the preview's (editor/core
// preview.h); a running GIF export renders its frames here too. Over a
// letter's still phase a left drag on a part poses it by inverse
// kinematics. A letter's reference image goes behind the hand or beside
// it (reference_images.cpp).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/app/orientation_gizmo.h"
#include "dactyl/app/viewport_pick.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/inverse_kinematics.h"
#include "panels.h"

namespace dactyl::editor {

EditorApp::Views EditorApp::ViewRects() const {
  const Rect hand = ShownReferenceLayout().hand;
  const bool split = preview_.Shown(state_) == Workspace::kLetter &&
                     (second_view_ || (compare_beside_ && ComparedLetter() != nullptr));
  if (!split) return {hand, std::nullopt};
  Rect left = hand, right = hand;
  left.w = std::floor(hand.w / 2);
  right.x = hand.x + left.w;
  right.w = hand.w - left.w;
  return {left, right};
}

gl::Camera EditorApp::ViewCamera() const {
  // Half as wide, a split view sees the hand from farther, so that a hand
  // held sideways (H, G) still fits (sqrt 2: between keeping its size and
  // keeping the width it was framed for).
  gl::Camera camera = camera_;
  if (ViewRects().second) camera.set_distance(camera_.distance() * 1.41421356f);
  return camera;
}

const Letter* EditorApp::ComparedLetter() const {
  const Letter* l = doc().FindLetter(compare_letter_);
  // Or, comparing with another alphabet, its letter of the same name.
  const Letter* selected = doc().FindLetter(state_.letter);
  if (compare_letter_ < 0 && other_alphabet_ && selected != nullptr) {
    const int i = other_alphabet_->FindLetter(selected->name);
    l = i >= 0 ? &other_alphabet_->letters[i] : nullptr;
  }
  if (l == nullptr || !l->loaded || !l->gesture.IsValid()) return nullptr;
  return preview_.Shown(state_) == Workspace::kLetter ? l : nullptr;
}

void EditorApp::DrawViewportCaption() {
  const std::string caption = preview_.Caption(doc(), state_);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  // A reference image beside the hand: a thin line between the two.
  if (const ReferenceImage* r = ShownReference();
      r && r->placement == ReferencePlacement::kBeside) {
    const float x = ShownReferenceLayout().area.x;
    draw->AddLine(ImVec2(x, viewport_.y), ImVec2(x, viewport_.y + viewport_.h),
                  IM_COL32(120, 128, 140, 160));
  }
  // A caption on a light box, top-left at `where`; its height.
  const auto tag = [&](ImVec2 where, const std::string& text, ImU32 color) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    draw->AddRectFilled(ImVec2(where.x - 4, where.y - 2),
                        ImVec2(where.x + size.x + 4, where.y + size.y + 2),
                        IM_COL32(255, 255, 255, 190), 3);
    draw->AddText(where, color, text.c_str());
    return size.y;
  };
  const ImVec2 at(viewport_.x + 10, viewport_.y + 8);
  const float line = tag(at, caption, IM_COL32(30, 32, 36, 255)) + 8;
  // The letter compared as a ghost, under the caption; the second view's
  // own caption, and a line between the two views.
  const Views views = ViewRects();
  const Letter* compared = ComparedLetter();
  const ImU32 blue = IM_COL32(40, 70, 140, 255);
  // "of German manual alphabet" when it is another alphabet's.
  const std::string of = compared != nullptr && compare_letter_ < 0 && other_alphabet_
                             ? " of " + other_alphabet_->name
                             : "";
  if (compared != nullptr && !compare_beside_) {
    tag(ImVec2(at.x, at.y + line), "Ghost: " + compared->name + " (hold)" + of, blue);
  }
  if (views.second) {
    draw->AddLine(ImVec2(views.second->x, views.second->y),
                  ImVec2(views.second->x, views.second->y + views.second->h),
                  IM_COL32(120, 128, 140, 160));
    std::string second = std::string(gl::ViewName(second_view_.value_or(gl::View::kSide)));
    second = static_cast<char>(std::toupper(static_cast<unsigned char>(second[0]))) +
             second.substr(1) + " view";  // "Side view"
    if (compared != nullptr && compare_beside_) second = compared->name + " (hold)" + of;
    tag(ImVec2(views.second->x + 10, views.second->y + 8), second, blue);
  }
  // Which way is up, the thumb side and the viewer, bottom left.
  const float gizmo = 84;
  app::DrawOrientationGizmo(draw, camera_, state_.left_hand, viewport_.x + 8,
                            viewport_.y + viewport_.h - gizmo - 8, gizmo);
}

bool EditorApp::PhaseShownStill() const {
  return preview_.Shown(state_) == Workspace::kLetter && !state_.playing && state_.time <= 0;
}

void EditorApp::ViewportMouse(const app::MouseFrame& mouse) {
  // The hand's part of the viewport (its left half beside an image).
  const Rect v = ViewRects().main;
  const bool inside = mouse.x >= viewport_.x && mouse.x < viewport_.x + viewport_.w &&
                      mouse.y >= viewport_.y && mouse.y < viewport_.y + viewport_.h;
  const bool on_hand =
      mouse.x >= v.x && mouse.x < v.x + v.w && mouse.y >= v.y && mouse.y < v.y + v.h;
  const bool free_mouse = inside && !ImGui::GetIO().WantCaptureMouse && !DialogOpen();
  const bool pressed = mouse.left && !left_before_;
  left_before_ = mouse.left;
  // Only the still phase of a letter can be posed (not a word or a
  // transition playing).
  const Letter* letter = doc().FindLetter(state_.letter);
  const bool posable = PhaseShownStill() && letter != nullptr && letter->loaded &&
                       state_.phase >= 0 &&
                       state_.phase < static_cast<int>(letter->gesture.phases.size());
  hover_node_ = -1;
  if (!posable) {
    if (drag_.active) history().Seal();
    drag_.active = false;
    camera_mouse_.Apply(mouse, free_mouse, v.h, &camera_);
    return;
  }
  const Phase& phase = letter->gesture.phases[state_.phase];
  // Shift: the wrist moves too (a fingertip reaches farther, the hand turns
  // toward it); without it the wrist and the other chains stay put.
  const bool with_wrist = ImGui::GetIO().KeyShift;
  std::vector<Transform> nodes(model_.node_count());
  ComputeForwardKinematics(model_, phase, nodes.data(), model_.node_count());
  const gl::Camera view_camera = ViewCamera();  // As drawn.
  const app::Ray ray =
      app::RayThrough(view_camera, static_cast<float>(mouse.x - v.x),
                      static_cast<float>(mouse.y - v.y), v.w, v.h, state_.left_hand);
  if (drag_.active) {
    camera_mouse_.Apply(mouse, false, v.h, &camera_);  // Follows the pointer only.
    if (!mouse.left) {
      drag_.active = false;
      history().Seal();  // One drag, one undo step.
      return;
    }
    Vec3 target;
    if (!app::OnFacingPlane(ray, drag_.anchor, drag_.facing, &target)) return;
    const std::vector<int> dofs = IkDofs(model_, drag_.node, with_wrist);
    Phase posed = phase;
    SolveIk(model_, {drag_.node, drag_.local, target}, dofs, &posed);
    // Tenths of a degree, as the sliders show them (and the files stay
    // readable); inside the limits, which the solve kept.
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      posed[d] = std::clamp(std::round(posed[d] * 10) / 10, info.min, info.max);
    }
    hover_node_ = drag_.node;
    if (posed != phase && !dofs.empty()) {
      // "Undo Drag of the Thumb", "Undo Drag of the Wrist", "Undo Drag of
      // the Index and the wrist".
      const std::string part(GetDofInfo(dofs.back()).group);
      Execute(SetPhase(
          state_.letter, state_.phase, phase, posed,
          "Drag of the " + part + (with_wrist && part != "Wrist" ? " and the wrist" : "")));
    }
    return;
  }
  Vec3 grabbed{};
  const int capsule = free_mouse && on_hand ? app::PickCapsule(review().collisions(), nodes.data(),
                                                               ray, nullptr, &grabbed)
                                            : -1;
  if (capsule >= 0) {
    const int node = review().collisions().capsules()[capsule].node;
    if (!IkDofs(model_, node, false).empty()) hover_node_ = node;  // Not the forearm.
  }
  // A click selects the part (its sliders highlighted) or, beside the
  // hand, none.
  if (pressed && free_mouse) {
    state_.part_dofs =
        hover_node_ >= 0 ? IkDofs(model_, hover_node_, with_wrist) : std::vector<int>{};
  }
  if (pressed && hover_node_ >= 0) {
    const glm::vec3 forward = view_camera.target() - view_camera.Eye();
    drag_.facing = {state_.left_hand ? -forward.x : forward.x, forward.y, forward.z};
    // The point taken hold of: under the pointer, on the plane facing the
    // camera through the part's axis; held in the part's frame, it stays
    // under the pointer (a fingertip, a knuckle, the middle of a segment).
    if (!app::OnFacingPlane(ray, grabbed, drag_.facing, &drag_.anchor)) drag_.anchor = grabbed;
    const Transform& frame = nodes[hover_node_];
    const Vec3 d = drag_.anchor - frame.t;
    drag_.active = true;
    drag_.node = hover_node_;
    drag_.local = {Dot(d, frame.x), Dot(d, frame.y), Dot(d, frame.z)};
    history().Seal();  // The drag starts a step of its own.
    camera_mouse_.Apply(mouse, false, v.h, &camera_);
    return;
  }
  camera_mouse_.Apply(mouse, free_mouse, v.h, &camera_);
}

void EditorApp::DrawViewport(int fb_width, int fb_height) {
  if (frame_export_.running()) {
    const std::string path = frame_export_.path();
    const int total = frame_export_.total();
    const char* what = frame_export_.video() ? "Video" : "GIF";
    const Problems p = frame_export_.Step(model_, *renderer_, 3);
    if (p.HasErrors()) {
      status_ = std::string(what) + " not written: " + p[0].ToString();
    } else if (!frame_export_.running()) {
      status_ = "Exported " + path + " (" + std::to_string(total) + " frames)";
    }
    if (p.HasErrors() || !frame_export_.running()) {
      std::printf("%s\n", status_.c_str());
      std::fflush(stdout);
    }
  }
  Phase pose;
  const Workspace shown = preview_.SamplePose(doc(), state_, &pose);
  ComputeForwardKinematics(model_, pose, nodes_.data(), model_.node_count());
  renderer_->ClearTints();
  // The part under the pointer (or dragged) and the chain a drag moves.
  if (hover_node_ >= 0 && shown == Workspace::kLetter) {
    const std::vector<int> dofs = IkDofs(model_, hover_node_, ImGui::GetIO().KeyShift);
    for (int i = 0; i < model_.node_count(); ++i) {
      for (const Channel& c : model_.nodes()[i].channels) {
        if (std::find(dofs.begin(), dofs.end(), c.dof) != dofs.end()) {
          renderer_->SetTint(i, {0.2f, 0.75f, 0.35f, i == hover_node_ ? 0.6f : 0.3f});
        }
      }
    }
  }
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
  // The viewport and the hand's part of it in framebuffer pixels, GL's
  // bottom-left origin.
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const auto framebuffer = [&](const Rect& r, int* rx, int* ry, int* rw, int* rh) {
    *rx = int(r.x * scale.x);
    *rw = int(r.w * scale.x);
    *rh = int(r.h * scale.y);
    *ry = fb_height - int((r.y + r.h) * scale.y);
  };
  int vx, vy, vw, vh;
  framebuffer(viewport_, &vx, &vy, &vw, &vh);
  if (vw <= 0 || vh <= 0 || vx + vw > fb_width) return;
  const ReferenceImage* reference = shown == Workspace::kLetter ? ShownReference() : nullptr;
  int x = vx, y = vy, w = vw, h = vh;
  gl::RenderOptions options;
  if (reference != nullptr) {
    // The background, the image, then the hand over it.
    renderer_->ClearInto(vx, vy, vw, vh);
    DrawReferenceImage(*reference, fb_height);
    options.background = false;
  }
  const Views views = ViewRects();
  framebuffer(views.main, &x, &y, &w, &h);
  options.skeleton = options.joint_axes = state_.skeleton;
  options.mirror = state_.left_hand;
  options.segments = state_.segments;
  const gl::Camera view_camera = ViewCamera();
  renderer_->DrawInto(nodes_.data(), view_camera, x, y, w, h, options);
  const Letter* letter = doc().FindLetter(state_.letter);
  const bool still = PhaseShownStill();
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
      renderer_->DrawInto(nodes_.data(), view_camera, x, y, w, h, ghost);
    }
  }
  const Letter* compared = ComparedLetter();
  if (compared != nullptr && !compare_beside_) {
    // The letter compared, as a blue ghost over the hand.
    ComputeForwardKinematics(model_, compared->gesture.Hold(), nodes_.data(), model_.node_count());
    for (int i = 0; i < model_.node_count(); ++i) {
      renderer_->SetTint(i, {0.15f, 0.35f, 1.f, 0.85f});
    }
    gl::RenderOptions ghost;
    ghost.opacity = 0.45f;
    ghost.mirror = state_.left_hand;
    ghost.segments = state_.segments;
    renderer_->DrawInto(nodes_.data(), view_camera, x, y, w, h, ghost);
  }
  if (views.second) {
    // The same pose from the second view, or the letter compared from the
    // first one's camera.
    gl::Camera camera = view_camera;
    const Phase* shown = &pose;
    if (second_view_) {
      gl::Camera preset;
      preset.SetView(*second_view_);
      camera.set_yaw(preset.yaw());
      camera.set_pitch(preset.pitch());
    } else if (compared != nullptr) {
      shown = &compared->gesture.Hold();
    }
    ComputeForwardKinematics(model_, *shown, nodes_.data(), model_.node_count());
    renderer_->ClearTints();
    framebuffer(*views.second, &x, &y, &w, &h);
    renderer_->DrawInto(nodes_.data(), camera, x, y, w, h, options);
  }
}

}  // namespace dactyl::editor
