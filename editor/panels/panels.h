// SPDX-License-Identifier: MIT
// The editor's panels, one file each. Each draws one ImGui window at the
// given rectangle and asks EditorApp for every change.
#ifndef DACTYL_EDITOR_PANELS_PANELS_H_
#define DACTYL_EDITOR_PANELS_PANELS_H_

#include <imgui.h>

#include <string>

namespace dactyl::editor {

class EditorApp;

void DrawAlphabetPanel(EditorApp& app, ImVec2 pos, ImVec2 size);
void DrawGesturePanel(EditorApp& app, ImVec2 pos, ImVec2 size);
// The selected letter's reference image, drawn into the Gesture panel
// (reference_panel.cpp).
void DrawReferenceImageSection(EditorApp& app);
void DrawProblemsPanel(EditorApp& app, ImVec2 pos, ImVec2 size);
// The tabbed windows (workspace_tabs.cpp): right, the phase sliders or the
// release table; bottom, the letter's timeline or the word preview. The
// chosen tabs set what the viewport plays (EditorState::workspace).
void DrawSidePanel(EditorApp& app, ImVec2 pos, ImVec2 size);
void DrawBottomPanel(EditorApp& app, ImVec2 pos, ImVec2 size);

// Tab contents, drawn into the current window.
void DrawPhaseSliders(EditorApp& app);
void DrawReleaseTable(EditorApp& app);
void DrawLookalikes(EditorApp& app);
void DrawLetterTimeline(EditorApp& app);
void DrawWordPreview(EditorApp& app);

// "Checking collisions… 43 %" while the collision check runs or is due
// (problems_panel.cpp); nothing otherwise.
void DrawCollisionProgress(const EditorApp& app);

// A text field editing `text`, however long (input_string.cpp); true when
// it changed it (or, with ImGuiInputTextFlags_EnterReturnsTrue, on Enter).
bool InputString(const char* id, const char* hint, std::string* text,
                 ImGuiInputTextFlags flags = 0);

// A dialog's message of what went wrong, in red.
inline void ErrorText(const std::string& error) {
  ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", error.c_str());
}
// Esc, pressed this frame: every dialog takes it as Cancel.
inline bool CancelKey() { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false); }
// Enter (or the keypad's), pressed this frame: a dialog without a text
// field takes it as its first button (Save, Restore, OK).
inline bool ConfirmKey() {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false);
}

// The flags every fixed panel uses.
inline constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings;

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_PANELS_PANELS_H_
