// SPDX-License-Identifier: MIT
// Word preview: a text box and transport (play, pause, restart, loop,
// speed), the letter strip exactly as dactyl-play draws it, and a text file
// to load (typed or browsed for). Spelled by the runtime's speller with the
// alphabet's release table, as the player does; edits to a letter show at
// once.
#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/app/text_strip.h"
#include "panels.h"

namespace dactyl::editor {

void DrawWordPreview(EditorApp& app) {
  app::PlayerState& word = app.word();
  EditorState& state = app.state();
  std::string& path = app.panel_text().word_file;
  std::string& error = app.panel_text().word_file_error;
  // The whole text, however long (a loaded file may hold 64 KB).
  std::string text = word.text();
  ImGui::SetNextItemWidth(-1);
  if (InputString("##word", "type a word or a sentence to spell", &text)) {
    word.SetText(text);
    state.workspace = Workspace::kWord;  // The word being typed is what plays.
  }
  if (ImGui::Button(word.paused() ? "Play" : "Pause")) word.TogglePause();
  ImGui::SameLine();
  if (ImGui::Button("|<")) word.Restart();
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &state.word_loop);
  ImGui::SameLine();
  float speed = word.speed();
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("##speed", &speed, kMinSpeed, kMaxSpeed, "speed %.2fx",
                         ImGuiSliderFlags_Logarithmic) &&
      speed > 0) {
    word.ScaleSpeed(speed / word.speed());
  }
  const Timeline& t = word.spelled().timeline;
  const float duration = t.Duration();
  const int letters = static_cast<int>(t.letters.size());
  ImGui::Text("%.2f / %.2f s · %d letters", word.time(), duration, letters);
  if (duration > 0 && letters > 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("(%.1f letters/s)", letters / duration);
  }

  Phase pose;
  const TimelineSample sample = word.Sample(&pose);
  ImGui::PushStyleColor(ImGuiCol_ChildBg, IM_COL32(250, 250, 252, 255));
  ImGui::BeginChild(
      "strip", ImVec2(0, ImGui::GetTextLineHeight() + 8 + 2 * ImGui::GetStyle().WindowPadding.y),
      true, ImGuiWindowFlags_NoScrollbar);
  app::DrawTextStrip(word.text(), word.spelled(), word.text().empty() ? -1 : sample.letter,
                     ImGui::GetContentRegionAvail().x);
  ImGui::EndChild();
  ImGui::PopStyleColor();
  if (!word.spelled().skipped.empty()) {
    ImGui::TextDisabled("struck through: not in this alphabet");
  }

  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 180);
  if (app.TakeFocus(&path)) ImGui::SetKeyboardFocusHere();
  const bool enter =
      InputString("##file", "text file to spell", &path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  app.BrowseButton("browse text",
                   app::FilesRequest(app::ChooserKind::kOpenFile, "Text file to spell",
                                     "Text files", {"*.txt", "*.text"}),
                   kTextFolders, &path);
  ImGui::SameLine();
  if ((ImGui::Button("Load file") || enter) && !path.empty()) {
    const Problems loaded = app.LoadWordFile(path);
    error = loaded.HasErrors() ? loaded.begin()->ToString() : "";
    if (error.empty()) app.RememberFolder(kTextFolders, path);
  }
  if (!error.empty()) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", error.c_str());
  ImGui::BeginDisabled(word.spelled().timeline.letters.empty());
  if (ImGui::Button("Export glTF...")) app.RequestWordExport(false);
  ImGui::SameLine();
  ImGui::BeginDisabled(app.gif_export().running());
  if (ImGui::Button("Export GIF...")) app.RequestWordExport(true);
  ImGui::EndDisabled();
  ImGui::EndDisabled();
}

}  // namespace dactyl::editor
