// SPDX-License-Identifier: MIT
// What `dactyl check` finds (file:line); clicking one selects its letter.
// While the collision check runs on its thread, the list is the last
// check's and says how far the new one is.
#include <string>

#include "../app/editor_app.h"
#include "panels.h"

namespace dactyl::editor {

void DrawCollisionProgress(const EditorApp& app) {
  if (!app.collisions().checking()) return;
  ImGui::TextDisabled("Checking collisions… %.0f %%", 100 * app.collisions().progress());
}

void DrawProblemsPanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  const std::string title = "Problems (" + std::to_string(app.problems().size()) + ")###Problems";
  ImGui::Begin(title.c_str(), nullptr, kPanelFlags | ImGuiWindowFlags_HorizontalScrollbar);
  DrawCollisionProgress(app);
  if (app.problems().empty() && !app.collisions().checking()) ImGui::TextDisabled("No problems.");
  int i = 0;
  // Paths inside the alphabet's folder are shown from there.
  const std::string prefix = app.doc().dir() + "/";
  for (const Problem& problem : app.problems()) {
    Problem p = problem;
    if (p.path.rfind(prefix, 0) == 0) p.path = p.path.substr(prefix.size());
    ImGui::PushID(i++);
    const ImVec4 color = p.severity == Severity::kError ? ImVec4(0.75f, 0.1f, 0.1f, 1)
                                                        : ImVec4(0.6f, 0.45f, 0.05f, 1);
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    if (ImGui::Selectable(p.ToString().c_str(), false, ImGuiSelectableFlags_None,
                          ImVec2(ImGui::CalcTextSize(p.ToString().c_str()).x, 0))) {
      // Select the letter whose file the problem names.
      const Document& doc = app.doc();
      for (int k = 0; k < doc.letter_count(); ++k) {
        const std::string& file = doc.alphabet().letters[k].file;
        if (p.path.size() >= file.size() &&
            p.path.compare(p.path.size() - file.size(), file.size(), file) == 0) {
          app.state().letter = doc.IdAt(k);
        }
      }
    }
    ImGui::PopStyleColor();
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace dactyl::editor
