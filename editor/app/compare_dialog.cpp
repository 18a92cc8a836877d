// SPDX-License-Identifier: MIT
// View -> Compare with -> Another alphabet: the selected letter beside (or
// under, as a ghost) the letter of the same name in another alphabet, read
// from its folder (or a bundled alphabet's name) and never written.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "../panels/panels.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "editor_app.h"

namespace dactyl::editor {

bool EditorApp::LoadCompareAlphabet(const std::string& folder, std::string* error) {
  const std::string dir = ResolveAlphabetDir(folder, data_dir_);
  Result<Alphabet> other = LoadAlphabet(dir);
  if (!other.ok()) {
    *error = other.problems.empty() ? "cannot read " + dir : other.problems[0].ToString();
    return false;
  }
  other_alphabet_ = std::move(*other.value);
  compare_letter_ = -1;
  status_ = "Comparing with " + other_alphabet_->name + " (" + dir + ")";
  std::printf("%s\n", status_.c_str());  // For scripts and tests.
  std::fflush(stdout);
  return true;
}

void EditorApp::DrawCompareAlphabetDialog() {
  CompareFields& f = compare_;
  if (asking_compare_) {
    f.error.clear();
    ImGui::OpenPopup("Compare with another alphabet");
    asking_compare_ = false;
  }
  if (!BeginDialog("Compare with another alphabet")) return;
  ImGui::TextDisabled(
      "Each letter is shown with the letter of the same name there\n"
      "(a folder, or a bundled alphabet's name: german). Nothing is written.");
  ImGui::SetNextItemWidth(420);
  if (ImGui::IsWindowAppearing() || TakeFocus(&f.folder)) ImGui::SetKeyboardFocusHere();
  const bool enter =
      InputString("##folder", "alphabet folder", &f.folder, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  BrowseButton("browse", AlphabetChooser("Alphabet to compare with"), kAlphabetFolders, &f.folder);
  if (!f.error.empty()) ErrorText(f.error);
  if ((ImGui::Button("Compare") || enter) && !f.folder.empty()) {
    if (LoadCompareAlphabet(f.folder, &f.error)) {
      RememberFolder(kAlphabetFolders, f.folder);
      ImGui::CloseCurrentPopup();
    } else {
      focus_field_ = &f.folder;  // Enter left the field: back to it, to type again.
      std::printf("Not compared: %s\n", f.error.c_str());  // For scripts and tests.
      std::fflush(stdout);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace dactyl::editor
