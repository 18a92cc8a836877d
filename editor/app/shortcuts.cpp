// SPDX-License-Identifier: MIT
// The editor's key shortcuts, as the window reports keys (GLFW's codes).
// In a text field Ctrl+Z and Ctrl+Y are the field's own undo and redo;
// while a dialog asks, only Ctrl+L works (an undo or save behind "Save the
// changes?" saved another version than the one asked about).
#define GLFW_INCLUDE_NONE  // Key codes only; no GL header.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "editor_app.h"

namespace dactyl::editor {

bool EditorApp::Shortcut(int key, int mods) {
  if (!(mods & GLFW_MOD_CONTROL)) return false;
  if (key == GLFW_KEY_L) state_.left_hand = !state_.left_hand;
  if (DialogOpen()) return false;
  if (key == GLFW_KEY_S) Save();
  const bool typing = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantTextInput;
  if (!typing) {
    if (key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT)) {
      Redo();
    } else if (key == GLFW_KEY_Z) {
      Undo();
    }
    if (key == GLFW_KEY_Y) Redo();
  }
  return key == GLFW_KEY_Q;
}

}  // namespace dactyl::editor
