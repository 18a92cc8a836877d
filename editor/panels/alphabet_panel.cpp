// SPDX-License-Identifier: MIT
// The letters of the alphabet, unsaved ones marked; the arrow keys move
// between them.
#include <algorithm>
#include <cctype>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/motion/speller.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

// Why `name` cannot be a new letter name of `doc` (except for letter
// `self`), or "".
std::string NameProblem(const Document& doc, const std::string& name, LetterId self) {
  if (name.empty()) return "Type the letter (one or more characters).";
  std::string problem = LetterProblem(doc.alphabet(), name, name + ".xml", doc.IndexOf(self));
  if (!problem.empty()) problem[0] = static_cast<char>(std::toupper(problem[0]));
  return problem;
}

// A popup asking for a letter name; true when confirmed with a valid one.
bool NamePopup(const char* id, const Document& doc, LetterId self, std::string* name) {
  bool done = false;
  if (ImGui::BeginPopup(id)) {
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = InputString("##name", "", name, ImGuiInputTextFlags_EnterReturnsTrue);
    const std::string problem = NameProblem(doc, *name, self);
    if (!problem.empty()) ImGui::TextDisabled("%s", problem.c_str());
    ImGui::BeginDisabled(!problem.empty());
    if ((ImGui::Button("OK") || enter) && problem.empty()) {
      done = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return done;
}

// The buttons for adding, renaming, duplicating and deleting letters.
void LetterActions(EditorApp& app) {
  std::string& name = app.panel_text().letter_name;
  const Document& doc = app.doc();
  EditorState& state = app.state();
  const Letter* selected = doc.FindLetter(state.letter);
  if (ImGui::Button("Add")) {
    name.clear();
    ImGui::OpenPopup("add letter");
  }
  if (NamePopup("add letter", doc, -1, &name)) {
    Letter letter;
    letter.name = name;
    letter.file = letter.name + ".xml";
    letter.loaded = true;
    letter.gesture.phases = {Phase{}, Phase{}};
    app.Execute(AddLetter(doc.letter_count(), letter));
    app.history().Seal();
    state.letter = doc.IdAt(doc.letter_count() - 1);
    state.phase = 0;
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(selected == nullptr);
  if (ImGui::Button("Rename") && selected != nullptr) {
    name = selected->name;
    ImGui::OpenPopup("rename letter");
  }
  if (NamePopup("rename letter", doc, state.letter, &name)) {
    app.Execute(RenameLetter(doc, state.letter, name, name + ".xml"));
    app.history().Seal();
  }
  if (ImGui::Button("Duplicate") && selected != nullptr) {
    name = selected->name + "2";
    ImGui::OpenPopup("duplicate letter");
  }
  if (NamePopup("duplicate letter", doc, -1, &name) && selected != nullptr) {
    Letter copy = *selected;
    copy.name = name;
    copy.file = copy.name + ".xml";
    app.Execute(AddLetter(doc.IndexOf(state.letter) + 1, copy));
    app.history().Seal();
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete") && selected != nullptr) ImGui::OpenPopup("delete letter");
  if (ImGui::BeginPopup("delete letter")) {
    ImGui::Text("Delete %s? (Ctrl+Z brings it back.)", selected ? selected->name.c_str() : "");
    if (ImGui::Button("Delete") && selected != nullptr) {
      app.Execute(DeleteLetter(doc, state.letter));
      app.history().Seal();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  ImGui::EndDisabled();
}

// Selects letter `id` as a click on it does: its hold, from the start.
void SelectLetter(EditorApp& app, LetterId id) {
  EditorState& state = app.state();
  state.letter = id;
  state.ShowLetter();
  state.phase = std::max(0, app.doc().FindLetter(id)->gesture.HoldIndex());
  state.time = 0;
}

// The arrow keys while the panel has the focus (and no text field): left
// and right step one letter, up and down one row of `columns`.
int ArrowStep(int columns) {
  if (!ImGui::IsWindowFocused() || ImGui::GetIO().WantTextInput) return 0;
  auto pressed = [](ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key)); };
  if (pressed(ImGuiKey_LeftArrow)) return -1;
  if (pressed(ImGuiKey_RightArrow)) return 1;
  if (pressed(ImGuiKey_UpArrow)) return -columns;
  if (pressed(ImGuiKey_DownArrow)) return columns;
  return 0;
}

}  // namespace

void DrawAlphabetPanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("Alphabet", nullptr, kPanelFlags);
  const Document& doc = app.doc();
  ImGui::TextDisabled("%s", doc.alphabet().name.c_str());
  LetterActions(app);
  ImGui::Separator();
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
    if (ImGui::Selectable(label.c_str(), selected, 0, ImVec2(cell, cell))) SelectLetter(app, id);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("%s (%s)%s", letter.name.c_str(), letter.file.c_str(),
                        letter.loaded ? "" : " — failed to load, see Problems");
    }
    ImGui::PopID();
    if ((i + 1) % columns != 0) ImGui::SameLine();
  }
  const int step = ArrowStep(columns);
  const int at = doc.IndexOf(app.state().letter);
  if (step != 0 && at >= 0) {
    SelectLetter(app, doc.IdAt(std::clamp(at + step, 0, doc.letter_count() - 1)));
  }
  ImGui::End();
}

}  // namespace dactyl::editor
