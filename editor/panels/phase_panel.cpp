// SPDX-License-Identifier: MIT
// Sliders for all 21 DOFs of the selected phase, grouped, with units and
// the anatomical limits as ranges. Ctrl+click types a value. One drag is
// one undo step. The DOFs of the part clicked in the viewport are
// highlighted.
#include <algorithm>
#include <string>

#include "../app/editor_app.h"
#include "panels.h"

namespace dactyl::editor {

void DrawPhaseSliders(EditorApp& app) {
  EditorState& state = app.state();
  state.hovered_dof = -1;
  const Letter* letter = app.doc().FindLetter(state.letter);
  if (letter == nullptr || letter->gesture.phases.empty()) {
    ImGui::TextDisabled("No phase selected");
    return;
  }
  const Phase phase = letter->gesture.phases[state.phase];
  ImGui::Text("%s, phase %d", letter->name.c_str(), state.phase + 1);
  // Compact rows: all 21 fit at 1280x800.
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4, 1));
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6, 3));
  std::string_view group;
  for (int d = 0; d < kDofCount; ++d) {
    const DofInfo& info = GetDofInfo(d);
    if (info.group != group) {
      group = info.group;
      ImGui::TextDisabled("%.*s", static_cast<int>(group.size()), group.data());
    }
    ImGui::PushID(d);
    float value = phase[d];
    const std::string format = "%.1f " + std::string(UnitSymbol(info.unit));
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
    // AlwaysClamp: a value typed with Ctrl+click stays inside the limits.
    if (ImGui::SliderFloat("##v", &value, info.min, info.max, format.c_str(),
                           ImGuiSliderFlags_AlwaysClamp)) {
      app.Execute(SetDof(state.letter, state.phase, d, phase[d], value));
      state.ShowLetter();  // What is edited is what the viewport shows.
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) app.history().Seal();
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) state.hovered_dof = d;
    ImGui::SameLine();
    if (ImGui::SmallButton("0") && phase[d] != 0) {
      app.Execute(SetDof(state.letter, state.phase, d, phase[d], 0));
      state.ShowLetter();
      app.history().Seal();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Reset %s to 0", info.name.data());
    ImGui::SameLine();
    // The group is the heading: "Thumb CMC flexion" reads "CMC flexion".
    std::string_view label = info.label;
    if (label.size() > group.size() + 1 && label.substr(0, group.size()) == group) {
      label.remove_prefix(group.size() + 1);
    }
    std::string text(label);
    if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = char(text[0] - 'a' + 'A');
    // The DOFs of the part clicked in the viewport stand out.
    const bool part =
        std::find(state.part_dofs.begin(), state.part_dofs.end(), d) != state.part_dofs.end();
    if (part) {
      ImGui::TextColored(ImVec4(0.1f, 0.55f, 0.25f, 1), "%s", text.c_str());
    } else {
      ImGui::TextUnformatted(text.c_str());
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s (%s), %g .. %g %s", info.label.data(), info.name.data(), info.min,
                        info.max, UnitSymbol(info.unit).data());
    }
    ImGui::PopID();
  }
  ImGui::PopStyleVar(2);
}

}  // namespace dactyl::editor
