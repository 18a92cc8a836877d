// SPDX-License-Identifier: MIT
// The phases of the selected letter: select, add, duplicate, delete, move,
// reset to rest, copy and paste (whole, or one part of the hand), presets,
// tuning the release; under them its reference image.
#include <algorithm>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/editor/pose_presets.h"
#include "panels.h"

namespace dactyl::editor {

void DrawGesturePanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("Gesture", nullptr, kPanelFlags);
  EditorState& state = app.state();
  const Letter* letter = app.doc().FindLetter(state.letter);
  if (letter == nullptr) {
    ImGui::TextDisabled("No letter selected");
    ImGui::End();
    return;
  }
  const Gesture& g = letter->gesture;
  ImGui::Text("Letter %s — %zu phases", letter->name.c_str(), g.phases.size());
  // A letter whose file did not load has no phases to edit (Problems says
  // why); nor has the selection a phase past the last.
  if (g.phases.empty() || state.phase < 0 || state.phase >= static_cast<int>(g.phases.size())) {
    ImGui::TextDisabled("%s",
                        letter->loaded ? "No phase selected" : "Failed to load: see Problems");
    ImGui::End();
    return;
  }
  for (int p = 0; p < static_cast<int>(g.phases.size()); ++p) {
    std::string label = "Phase " + std::to_string(p + 1);
    if (p == g.HoldIndex()) label += "  (hold)";
    if (p == g.ReleaseIndex()) label += "  (release)";
    ImGui::PushID(p);
    if (ImGui::Selectable(label.c_str(), state.phase == p)) {
      state.phase = p;
      state.ShowLetter();
    }
    ImGui::PopID();
  }
  // Up and down step through the phases while the panel has the focus.
  if (ImGui::IsWindowFocused() && !ImGui::GetIO().WantTextInput) {
    const int last = static_cast<int>(g.phases.size()) - 1;
    int step = 0;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) step = -1;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) step = 1;
    if (step != 0) {
      state.phase = std::clamp(state.phase + step, 0, last);
      state.ShowLetter();
    }
  }
  ImGui::Separator();
  const int p = state.phase;
  auto edit = [&](Gesture after, const char* what, int select) {
    app.Execute(ReplaceGesture(state.letter, g, std::move(after),
                               std::string(what) + " of " + letter->name));
    app.history().Seal();
    state.phase = select;
  };
  if (ImGui::Button("Duplicate")) {
    Gesture after = g;
    after.phases.insert(after.phases.begin() + p, g.phases[p]);
    edit(after, "Duplicate phase", p + 1);
  }
  ImGui::SameLine();
  if (ImGui::Button("Insert rest")) {
    Gesture after = g;
    after.phases.insert(after.phases.begin() + p, Phase{});
    edit(after, "Insert phase", p);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(g.phases.size() <= 2);
  if (ImGui::Button("Delete")) {
    Gesture after = g;
    after.phases.erase(after.phases.begin() + p);
    edit(after, "Delete phase", std::max(0, p - 1));
  }
  ImGui::EndDisabled();
  ImGui::BeginDisabled(p == 0);
  if (ImGui::ArrowButton("up", ImGuiDir_Up)) {
    Gesture after = g;
    std::swap(after.phases[p], after.phases[p - 1]);
    edit(after, "Move phase up", p - 1);
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(p + 1 >= static_cast<int>(g.phases.size()));
  if (ImGui::ArrowButton("down", ImGuiDir_Down)) {
    Gesture after = g;
    std::swap(after.phases[p], after.phases[p + 1]);
    edit(after, "Move phase down", p + 1);
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Reset to rest")) {
    Gesture after = g;
    after.phases[p] = Phase{};
    edit(after, "Reset phase", p);
  }
  if (ImGui::Button("Copy phase")) {
    state.clipboard = g.phases[p];
    state.clipboard_from = letter->name + " " + std::to_string(p + 1);
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!state.clipboard.has_value());
  if (ImGui::Button("Paste phase") && state.clipboard) {
    Gesture after = g;
    after.phases[p] = *state.clipboard;
    edit(after, "Paste phase", p);
  }
  ImGui::EndDisabled();
  if (ImGui::Button("Preset...")) ImGui::OpenPopup("preset");
  if (ImGui::BeginPopup("preset")) {
    ImGui::TextDisabled("Thumb and fingers (the wrist stays)");
    for (PosePreset preset : kPosePresets) {
      const std::string name(PresetName(preset));
      if (ImGui::MenuItem(name.c_str())) {
        Gesture after = g;
        after.phases[p] = WithPreset(g.phases[p], preset);
        edit(after, (name + " preset").c_str(), p);
      }
    }
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(!state.clipboard.has_value());
  if (ImGui::Button("Paste part...")) ImGui::OpenPopup("paste part");
  ImGui::EndDisabled();
  if (state.clipboard && ImGui::BeginPopup("paste part")) {
    ImGui::TextDisabled("From %s:", state.clipboard_from.c_str());
    for (std::string_view group : DofGroups()) {
      const std::string name(group);
      if (ImGui::MenuItem(name.c_str())) {
        Gesture after = g;
        after.phases[p] = WithGroupFrom(g.phases[p], *state.clipboard, group);
        edit(after, ("Paste " + name).c_str(), p);
      }
    }
    ImGui::EndPopup();
  }
  if (state.clipboard) ImGui::TextDisabled("Copied: %s", state.clipboard_from.c_str());
  ImGui::Separator();
  const ReleaseTuner& tuner = app.tuner();
  ImGui::BeginDisabled(tuner.busy() || !letter->loaded);
  if (ImGui::Button("Tune release")) app.TuneSelectedRelease();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip(
        "Searches a release phase from which the hand reaches every other letter\n"
        "without fingers passing through each other (as dactyl release tune).\n"
        "One undo step; applied only when better.");
  }
  if (tuner.busy()) {
    ImGui::SameLine();
    ImGui::TextDisabled("tuning...");
  }
  DrawReferenceImageSection(app);
  ImGui::End();
}

}  // namespace dactyl::editor
