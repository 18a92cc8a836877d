// SPDX-License-Identifier: MIT
// The Look-alikes tab: which pairs of letters look alike from the viewer's
// side (as `dactyl check --confusable`), closest first, with the DOFs that
// would set them apart; a click on a pair shows its first letter with the
// second as a ghost over it.
#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/model/dof.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

// "thumb CMC abduction +, index MCP flexion -": the DOFs of a's hold that
// would set the pair apart fastest.
std::string SeparatingText(const LetterLikeness& l) {
  std::string text;
  for (size_t i = 0; i < l.separating.size(); ++i) {
    if (l.separating[i] < 0) continue;
    if (!text.empty()) text += ", ";
    text += std::string(GetDofInfo(l.separating[i]).label) + (l.direction[i] > 0 ? " +" : " -");
  }
  return text;
}

bool show_all = false;

}  // namespace

void DrawLookalikes(EditorApp& app) {
  ImGui::BeginDisabled(app.lookalikes_busy());
  if (ImGui::Button("Check look-alikes")) app.CheckLookalikes();
  ImGui::EndDisabled();
  if (app.lookalikes_busy()) {
    ImGui::SameLine();
    ImGui::TextDisabled("comparing...");
  }
  ImGui::SameLine();
  ImGui::Checkbox("Every pair", &show_all);
  ImGui::TextWrapped(
      "Pairs whose holds look alike from the viewer's side: the joints and fingertips within "
      "12 mm, or within 25 mm with 80 %% of the silhouettes overlapping. Click a pair to see "
      "the second letter as a ghost over the first.");
  const std::optional<LookalikeResult>& result = app.lookalikes();
  if (!result) {
    ImGui::TextDisabled("Not checked yet.");
    return;
  }
  ImGui::Text("%d of %zu pairs look alike", result->flagged, result->pairs.size());
  if (result->problems.HasErrors()) {
    ImGui::TextColored(ImVec4(0.75f, 0.45f, 0.1f, 1), "Landmarks only: %s",
                       result->problems[0].message.c_str());
  }
  ImGui::Separator();
  ImGui::BeginChild("pairs");
  int shown = 0;
  for (size_t i = 0; i < result->pairs.size(); ++i) {
    const LookalikeResult::Pair& p = result->pairs[i];
    if (!p.alike && !show_all) continue;
    ++shown;
    char numbers[48];
    const float overlap = p.likeness.overlap;
    if (overlap >= 0) {
      std::snprintf(numbers, sizeof numbers, "   %.1f mm   %.0f %%", p.likeness.distance * 1000,
                    overlap * 100);
    } else {
      std::snprintf(numbers, sizeof numbers, "   %.1f mm", p.likeness.distance * 1000);
    }
    // The names are the author's: drawn as text, so a "##" in one is no ID.
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::Selectable("##pair")) app.CompareLookalike(p);
    const bool hovered = ImGui::IsItemHovered();
    ImGui::SameLine(ImGui::GetStyle().ItemSpacing.x);
    const std::string label = p.a + " / " + p.b + numbers;
    if (p.alike) {
      ImGui::TextUnformatted(label.c_str());
    } else {
      ImGui::TextDisabled("%s", label.c_str());
    }
    ImGui::PopID();
    if (hovered) {
      ImGui::SetTooltip("%s / %s: %s\nTo set them apart, move %s's %s", p.a.c_str(), p.b.c_str(),
                        p.alike ? "look alike" : "look different enough", p.a.c_str(),
                        SeparatingText(p.likeness).c_str());
    }
  }
  if (shown == 0) ImGui::TextDisabled("No two letters look alike.");
  ImGui::EndChild();
}

}  // namespace dactyl::editor
