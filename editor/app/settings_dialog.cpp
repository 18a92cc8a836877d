// SPDX-License-Identifier: MIT
// Edit -> Alphabet settings: the alphabet's name, language, hand and timing
// defaults, applied as one undo step and saved in alphabet.json. Every
// value typed is held to the range the manifest's reader accepts, so no
// value can make the file unloadable.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "../panels/panels.h"
#include "dactyl/io/alphabet_io.h"
#include "editor_app.h"

namespace dactyl::editor {
namespace {

// The timing setting `f` of `timing` as a typed number, held to its range.
void TimingInput(const TimingField& f, TimingSettings* timing) {
  float& value = timing->*(f.member);
  const std::string format = std::string("%.3g ") + f.unit;
  ImGui::SetNextItemWidth(160);
  if (ImGui::InputFloat(f.label, &value, 0, 0, format.c_str())) {
    // NaN fails every comparison: it becomes the floor.
    value = value >= f.lo ? std::min(value, static_cast<float>(f.hi)) : static_cast<float>(f.lo);
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s: %g to %g %s", f.key, f.lo, f.hi, f.unit);
  }
}

}  // namespace

void EditorApp::DrawSettingsDialog() {
  Alphabet& draft = settings_.draft;
  if (asking_settings_) {
    draft = doc().alphabet();
    draft.letters.clear();
    ImGui::OpenPopup("Alphabet settings");
    asking_settings_ = false;
  }
  if (!BeginDialog("Alphabet settings")) return;
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  InputString("Name", "the alphabet's name", &draft.name);
  InputString("Language", "BCP 47 tag: en, de, cs", &draft.language);
  int left = draft.handedness == Handedness::kLeft ? 1 : 0;
  ImGui::RadioButton("Right hand", &left, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Left hand", &left, 1);
  draft.handedness = left == 1 ? Handedness::kLeft : Handedness::kRight;
  ImGui::Separator();
  ImGui::TextDisabled("Timing defaults (every letter and word)");
  for (const TimingField& f : TimingFields()) TimingInput(f, &draft.timing);
  const bool named = !draft.name.empty();
  if (!named) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "Type the alphabet's name.");
  const bool enter = ConfirmKey();
  ImGui::BeginDisabled(!named);
  if ((ImGui::Button("OK") || enter) && named) {
    if (!SameSettings(draft, doc().alphabet())) {
      Execute(ReplaceSettings(doc(), draft, "Alphabet settings"));
      history().Seal();
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace dactyl::editor
