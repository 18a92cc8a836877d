// SPDX-License-Identifier: MIT
// Word preview: a text box and transport (play, pause, restart, loop,
// speed, a scrubber), the letter strip exactly as dactyl-play draws it (a
// click on a letter goes to its hold; each letter's times shown), and a
// text file to load (typed or browsed for). Spelled by the runtime's
// speller with the alphabet's release table, as the player does; edits to
// a letter show at once.
#include <algorithm>
#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/app/text_strip.h"
#include "dactyl/motion/partial_release.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

// `text` with every % doubled, to stand in a printf format.
std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

// The alphabet's name of spelled letter `l`; as typed in `text` when the
// alphabet changed since the word was spelled (it is spelled again at the
// next frame).
std::string LetterName(const Alphabet& alphabet, const std::string& text, const TimelineLetter& l) {
  if (l.letter_id >= 0 && l.letter_id < static_cast<int>(alphabet.letters.size())) {
    return alphabet.letters[l.letter_id].name;
  }
  return l.text_offset <= text.size() ? text.substr(l.text_offset, l.text_length) : "?";
}

// "L, 3 of 5: hold 0.14 s at 1.02 s, 0.21 s into it, then a partial
// release (thumb)": the times of letter `i` of the spelled word.
std::string LetterTimes(const Alphabet& alphabet, const std::string& text, const Timeline& t,
                        int i) {
  const TimelineLetter& l = t.letters[i];
  std::string after = "then the release";
  if (l.partial) {
    after = "then a partial release (" + ChainListText(l.partial_chains) + ")";
  } else if (!l.release_played) {
    after = "then straight on";
  }
  if (i + 1 == static_cast<int>(t.letters.size())) after = "the end";
  char times[160];
  std::snprintf(times, sizeof times, ", %d of %zu: hold %.2f s at %.2f s, %.2f s into it, ", i + 1,
                t.letters.size(), l.hold_end - l.hold_start, l.hold_start, l.hold_start - l.start);
  return LetterName(alphabet, text, l) + times + after;
}

}  // namespace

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
  Phase pose;
  const TimelineSample sample = word.Sample(&pose);
  // The scrubber: dragging it moves the playhead (and shows the word). It
  // reads the time and the current letter's hold: "0.78 / 2.86 s · L 3 of
  // 6, hold 0.14 s".
  char times[64];
  std::snprintf(times, sizeof times, " / %.2f s", duration);
  std::string format = std::string("%.2f") + times;
  if (!word.text().empty() && sample.letter >= 0 && sample.letter < letters) {
    const TimelineLetter& l = t.letters[sample.letter];
    std::snprintf(times, sizeof times, " %d of %d, hold %.2f s", sample.letter + 1, letters,
                  l.hold_end - l.hold_start);
    format += " · " + Escaped(LetterName(app.doc().alphabet(), word.text(), l)) + times;
  }
  ImGui::SetNextItemWidth(-1);
  float at = word.time();
  ImGui::BeginDisabled(duration <= 0);
  if (ImGui::SliderFloat("##scrub", &at, 0, std::max(duration, 0.01f), format.c_str())) {
    word.Seek(at);
    state.workspace = Workspace::kWord;
  }
  ImGui::EndDisabled();
  if (duration > 0 && ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%d letters in %.2f s (%.1f letters/s)", letters, duration,
                      letters / duration);
  }

  ImGui::PushStyleColor(ImGuiCol_ChildBg, IM_COL32(250, 250, 252, 255));
  ImGui::BeginChild(
      "strip", ImVec2(0, ImGui::GetTextLineHeight() + 8 + 2 * ImGui::GetStyle().WindowPadding.y),
      true, ImGuiWindowFlags_NoScrollbar);
  const app::TextStripPointer pointer =
      app::DrawTextStrip(word.text(), word.spelled(), word.text().empty() ? -1 : sample.letter,
                         ImGui::GetContentRegionAvail().x);
  if (pointer.hovered >= 0) {
    ImGui::SetTooltip("%s\nClick to go to its hold.",
                      LetterTimes(app.doc().alphabet(), word.text(), t, pointer.hovered).c_str());
  }
  if (pointer.clicked >= 0) {  // Jumps to the letter's hold.
    word.Seek(t.letters[pointer.clicked].hold_start);
    state.workspace = Workspace::kWord;
  }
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
  if (ImGui::Button("Export glTF...")) app.RequestWordExport(EditorApp::WordExportKind::kGltf);
  ImGui::SameLine();
  ImGui::BeginDisabled(app.frame_export().running());
  if (ImGui::Button("Export GIF...")) app.RequestWordExport(EditorApp::WordExportKind::kGif);
  ImGui::SameLine();
  if (ImGui::Button("Export video...")) app.RequestWordExport(EditorApp::WordExportKind::kVideo);
  ImGui::EndDisabled();
  ImGui::EndDisabled();
}

}  // namespace dactyl::editor
