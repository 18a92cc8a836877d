// SPDX-License-Identifier: MIT
#include "editor_app.h"

#include <imgui.h>

#include <algorithm>

#include "../panels/panels.h"
#include "dactyl/alphabet_collisions.h"
#include "dactyl/alphabet_io.h"
#include "dactyl/data_paths.h"
#include "dactyl/forward_kinematics.h"
#include "dactyl/hand_model_io.h"
#include "dactyl/mesh_io.h"
#include "dactyl/sample.h"
#include "dactyl/speller.h"

namespace dactyl::editor {
namespace {

constexpr float kLeftWidth = 250;
constexpr float kRightWidth = 400;
constexpr float kBottomHeight = 170;

}  // namespace

bool EditorApp::Init(const std::string& data_dir, std::string* error) {
  const std::string path = DefaultHandModelPath(data_dir);
  Result<HandModel> model = LoadHandModel(path);
  if (!model.ok()) {
    *error = model.problems.ToString();
    return false;
  }
  model_ = std::move(*model.value);
  Result<std::vector<Mesh>> meshes = LoadHandMeshes(model_, path);
  if (!meshes.ok()) {
    *error = meshes.problems.ToString();
    return false;
  }
  meshes_ = std::move(*meshes.value);
  renderer_ = std::make_unique<gl::HandRenderer>();
  nodes_.resize(model_.node_count());
  return renderer_->Init(model_, meshes_, error);
}

void EditorApp::Open(const std::string& dir) {
  Result<Alphabet> loaded = LoadAlphabet(dir);
  Alphabet alphabet = loaded.value ? std::move(*loaded.value) : Alphabet{};
  doc_ = Document(alphabet, dir);
  saved_ = alphabet;
  history_ = History();
  state_ = EditorState();
  state_.Clamp(doc_);
  if (const Letter* first = doc_.FindLetter(state_.letter)) {
    state_.phase = std::max(0, first->gesture.HoldIndex());
  }
  problems_ = loaded.problems;
  Recheck();
}

void EditorApp::Recheck() {
  // Load problems of letters that are still broken stay; collisions are
  // recomputed for the current gestures.
  Problems kept;
  for (const Problem& p : problems_) {
    if (p.message.rfind("hold phase:", 0) != 0) kept.Add(p);
  }
  kept.Append(CheckHoldCollisions(doc_.alphabet(), model_, doc_.dir()));
  problems_ = kept;
  state_.Clamp(doc_);
}

void EditorApp::Save() {
  const Problems p = doc_.Save();
  if (p.HasErrors()) {
    status_ = "Not saved: " + p[0].ToString();
    problems_.Append(p);
    return;
  }
  history_.MarkSaved();
  saved_ = doc_.alphabet();
  status_ = "Saved " + doc_.dir();
}

void EditorApp::Execute(std::unique_ptr<Command> command) {
  history_.Execute(doc_, std::move(command));
  Recheck();
}

void EditorApp::Undo() {
  if (history_.Undo(doc_)) Recheck();
}

void EditorApp::Redo() {
  if (history_.Redo(doc_)) Recheck();
}

bool EditorApp::RequestClose() {
  if (close_allowed_ || !dirty()) return true;
  asking_to_close_ = true;
  return false;
}

bool EditorApp::LetterDirty(LetterId id) const {
  const Letter* letter = doc_.FindLetter(id);
  if (letter == nullptr) return false;
  const int saved = saved_.FindLetter(letter->name);
  return saved < 0 || saved_.letters[saved].gesture != letter->gesture ||
         saved_.letters[saved].file != letter->file;
}

std::string EditorApp::Title() const {
  std::string title = "Dactyl editor — " +
                      (doc_.alphabet().name.empty() ? doc_.dir() : doc_.alphabet().name);
  if (dirty()) title += " *";
  return title;
}

void EditorApp::Frame(int width, int height, float dt) {
  // Playback of the selected letter.
  const int index = doc_.IndexOf(state_.letter);
  letter_timeline_ = index >= 0 ? SpellLetters({index}, doc_.alphabet()).timeline
                                : Timeline{};
  if (state_.playing) {
    state_.time += dt * state_.speed;
    if (state_.time > letter_timeline_.Duration()) {
      state_.time = state_.loop ? 0 : letter_timeline_.Duration();
      state_.playing = state_.loop;
    }
  }

  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Save", "Ctrl+S", false, dirty())) Save();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      const std::string undo = "Undo " + history_.UndoLabel();
      const std::string redo = "Redo " + history_.RedoLabel();
      if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, history_.CanUndo())) Undo();
      if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, history_.CanRedo())) Redo();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      for (gl::View v : {gl::View::kViewer, gl::View::kSigner, gl::View::kSide,
                         gl::View::kTop}) {
        const std::string name(gl::ViewName(v));
        if (ImGui::MenuItem((name + " view").c_str())) camera_.SetView(v);
      }
      ImGui::EndMenu();
    }
    if (!status_.empty()) ImGui::TextDisabled("   %s", status_.c_str());
    ImGui::EndMainMenuBar();
  }
  const float top = ImGui::GetFrameHeight();
  const float w = float(width), h = float(height);
  const float middle_h = (h - top) * 0.45f;
  DrawAlphabetPanel(*this, ImVec2(0, top), ImVec2(kLeftWidth, middle_h));
  DrawGesturePanel(*this, ImVec2(0, top + middle_h), ImVec2(kLeftWidth, h - top - middle_h));
  DrawPhasePanel(*this, ImVec2(w - kRightWidth, top), ImVec2(kRightWidth, h - top));
  const float center_w = w - kLeftWidth - kRightWidth;
  DrawTimelinePanel(*this, ImVec2(kLeftWidth, h - kBottomHeight),
                    ImVec2(center_w * 0.55f, kBottomHeight));
  DrawProblemsPanel(*this, ImVec2(kLeftWidth + center_w * 0.55f, h - kBottomHeight),
                    ImVec2(center_w * 0.45f, kBottomHeight));
  viewport_ = {kLeftWidth, top, center_w, h - top - kBottomHeight};

  if (asking_to_close_) {
    ImGui::OpenPopup("Unsaved changes");
    asking_to_close_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Save the changes to %s before closing?", doc_.alphabet().name.c_str());
    if (ImGui::Button("Save")) {
      Save();
      close_allowed_ = !dirty();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      close_allowed_ = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void EditorApp::DrawViewport(int fb_width, int fb_height) {
  Phase pose;
  const Letter* letter = doc_.FindLetter(state_.letter);
  if (state_.playing || state_.time > 0) {
    SampleTimeline(letter_timeline_, state_.time, &pose);
  } else if (letter != nullptr && letter->loaded && !letter->gesture.phases.empty()) {
    pose = letter->gesture.phases[state_.phase];
  }
  ComputeForwardKinematics(model_, pose, nodes_.data(), model_.node_count());
  renderer_->ClearTints();
  if (state_.hovered_dof >= 0) {
    for (int i = 0; i < model_.node_count(); ++i) {
      for (const Channel& c : model_.nodes()[i].channels) {
        if (c.dof == state_.hovered_dof) renderer_->SetTint(i, {0.2f, 0.55f, 1.f, 0.6f});
      }
    }
  }
  // The viewport in framebuffer pixels, GL's bottom-left origin.
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const int x = int(viewport_.x * scale.x);
  const int w = int(viewport_.w * scale.x);
  const int h = int(viewport_.h * scale.y);
  const int y = fb_height - int((viewport_.y + viewport_.h) * scale.y);
  if (w <= 0 || h <= 0 || x + w > fb_width) return;
  renderer_->DrawInto(nodes_.data(), camera_, x, y, w, h, gl::RenderOptions{});
}

}  // namespace dactyl::editor
