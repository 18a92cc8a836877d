// SPDX-License-Identifier: MIT
// The editor's panels, one file each. Each draws one ImGui window at the
// given rectangle and asks EditorApp for every change.
#ifndef DACTYL_EDITOR_PANELS_PANELS_H_
#define DACTYL_EDITOR_PANELS_PANELS_H_

#include <imgui.h>

namespace dactyl::editor {

class EditorApp;

void DrawAlphabetPanel(EditorApp& app, ImVec2 pos, ImVec2 size);
void DrawGesturePanel(EditorApp& app, ImVec2 pos, ImVec2 size);
void DrawPhasePanel(EditorApp& app, ImVec2 pos, ImVec2 size);
void DrawTimelinePanel(EditorApp& app, ImVec2 pos, ImVec2 size);
void DrawProblemsPanel(EditorApp& app, ImVec2 pos, ImVec2 size);

// The flags every fixed panel uses.
inline constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_PANELS_PANELS_H_
