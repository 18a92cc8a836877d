// SPDX-License-Identifier: MIT
// The letters of the alphabet, unsaved ones marked.
#include "../app/editor_app.h"
#include "panels.h"

namespace dactyl::editor {

void DrawAlphabetPanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("Alphabet", nullptr, kPanelFlags);
  const Document& doc = app.doc();
  ImGui::TextDisabled("%s", doc.alphabet().name.c_str());
  const float cell = ImGui::GetFontSize() * 2.4f;
  const int columns = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / (cell + 4)));
  for (int i = 0; i < doc.letter_count(); ++i) {
    const LetterId id = doc.IdAt(i);
    const Letter& letter = doc.alphabet().letters[i];
    ImGui::PushID(id);
    std::string label = letter.name;
    if (app.LetterDirty(id)) label += "*";
    if (!letter.loaded) label += "!";
    const bool selected = app.state().letter == id;
    if (ImGui::Selectable(label.c_str(), selected, 0, ImVec2(cell, cell))) {
      app.state().letter = id;
      app.state().phase = std::max(0, letter.gesture.HoldIndex());
      app.state().time = 0;
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s (%s)%s", letter.name.c_str(), letter.file.c_str(),
                        letter.loaded ? "" : " — failed to load, see Problems");
    }
    ImGui::PopID();
    if ((i + 1) % columns != 0) ImGui::SameLine();
  }
  ImGui::End();
}

}  // namespace dactyl::editor
