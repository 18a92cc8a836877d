// SPDX-License-Identifier: MIT
// The two tabbed windows and what they make the viewport play: the tab
// turned to last (the release table's plays the selected cell's
// transition, the word preview's the word), or the selected letter once a
// phase is edited (EditorState::ShowTabs, ShowLetter).
#include "../app/editor_app.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

// Flags that select a tab once, when the command line asked for it.
ImGuiTabItemFlags Select(const std::string& wanted, const char* name) {
  return wanted == name ? ImGuiTabItemFlags_SetSelected : 0;
}

// The tab asked for on the command line, until both windows have drawn.
std::string initial;

}  // namespace

void DrawSidePanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  const std::string tab = app.TakeInitialTab();
  if (!tab.empty()) initial = tab;
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("###Side", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  app.state().release_tab = false;
  if (ImGui::BeginTabBar("side")) {
    if (ImGui::BeginTabItem("Phase", nullptr, Select(initial, "phase"))) {
      DrawPhaseSliders(app);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Release table", nullptr, Select(initial, "release"))) {
      app.state().release_tab = true;
      DrawReleaseTable(app);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Look-alikes", nullptr, Select(initial, "lookalikes"))) {
      DrawLookalikes(app);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void DrawBottomPanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("###Bottom", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  app.state().word_tab = false;
  if (ImGui::BeginTabBar("bottom")) {
    if (ImGui::BeginTabItem("Letter timeline", nullptr, Select(initial, "timeline"))) {
      DrawLetterTimeline(app);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Word preview", nullptr, Select(initial, "word"))) {
      app.state().word_tab = true;
      DrawWordPreview(app);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
  initial.clear();         // Both windows have taken it.
  app.state().ShowTabs();  // After both panels (the side one draws first).
}

}  // namespace dactyl::editor
