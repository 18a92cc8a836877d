// SPDX-License-Identifier: MIT
// The main menu bar: File (open a typed or browsed folder, recent folders,
// new alphabet, save, word export, pose import), Edit (undo, redo, alphabet
// settings), View (camera views, what is drawn), and the status line after
// them.
#include <imgui.h>

#include <string>

#include "../panels/panels.h"
#include "editor_app.h"

namespace dactyl::editor {

void EditorApp::DrawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    const std::vector<std::string>& recent = session_.recent();
    if (ImGui::BeginMenu("Open recent", !recent.empty())) {
      // Opening changes the list: the chosen entry is copied, and the loop
      // ends there.
      for (size_t i = 0; i < recent.size(); ++i) {
        if (ImGui::MenuItem(recent[i].c_str())) {
          const std::string chosen = recent[i];
          RequestOpen(chosen);
          break;
        }
      }
      ImGui::EndMenu();
    }
    ImGui::SetNextItemWidth(280);
    if (InputString("##open", "alphabet folder, Enter to open", &open_path_,
                    ImGuiInputTextFlags_EnterReturnsTrue)) {
      RememberFolder(kAlphabetFolders, open_path_);
      RequestOpen(open_path_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    // The chosen folder comes back in the Open dialog, to confirm.
    if (BrowseButton("browse open", AlphabetChooser("Open an alphabet folder"), kAlphabetFolders,
                     &open_path_, [this] { asking_open_ = true; })) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::TextDisabled("(or drop a folder or gesture file on the window)");
    if (ImGui::MenuItem("New alphabet...")) asking_new_ = true;
    if (ImGui::MenuItem("Save", "Ctrl+S", false, dirty())) Save();
    ImGui::Separator();
    const bool word = !preview_.word().spelled().timeline.letters.empty();
    if (ImGui::MenuItem("Export word as glTF...", nullptr, false, word)) {
      RequestWordExport(WordExportKind::kGltf);
    }
    const bool idle = !frame_export_.running();  // One GIF or video at a time.
    if (ImGui::MenuItem("Export word as GIF...", nullptr, false, word && idle)) {
      RequestWordExport(WordExportKind::kGif);
    }
    if (ImGui::MenuItem("Export word as video...", nullptr, false, word && idle)) {
      RequestWordExport(WordExportKind::kVideo);
    }
    if (!word) ImGui::TextDisabled("(type a word in the Word preview tab first)");
    ImGui::Separator();
    const Letter* letter = doc().FindLetter(state_.letter);
    if (ImGui::MenuItem("Import pose from landmarks...", nullptr, false,
                        letter != nullptr && letter->loaded)) {
      asking_import_ = true;
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const History& history = session_.history();
    const std::string undo = "Undo " + history.UndoLabel();
    const std::string redo = "Redo " + history.RedoLabel();
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, history.CanUndo())) Undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, history.CanRedo())) Redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Alphabet settings...")) asking_settings_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    for (gl::View v : {gl::View::kViewer, gl::View::kSigner, gl::View::kSide, gl::View::kTop}) {
      const std::string name(gl::ViewName(v));
      if (ImGui::MenuItem((name + " view").c_str())) {
        camera_.SetView(v);
        FrameLetter();
      }
    }
    if (ImGui::MenuItem("Frame the letter")) FrameLetter();
    ImGui::Separator();
    ImGui::MenuItem("Skeleton and joint axes", nullptr, &state_.skeleton);
    ImGui::MenuItem("Ghosts of the previous and next phase", nullptr, &state_.ghosts);
    ImGui::MenuItem("Left hand (mirrored)", "Ctrl+L", &state_.left_hand);
    if (ImGui::BeginMenu("Hand mesh")) {
      const std::string skinned =
          hand_name_.empty() ? "Skinned hand" : "Skinned hand (" + hand_name_ + ")";
      if (ImGui::MenuItem(skinned.c_str(), nullptr, !state_.segments, skin_.has_value())) {
        state_.segments = false;
      }
      if (ImGui::MenuItem("Segments", nullptr, state_.segments)) state_.segments = true;
      ImGui::Separator();
      if (ImGui::MenuItem("A rigged hand (glTF)...")) asking_hand_ = true;
      if (ImGui::MenuItem("The bundled hand", nullptr, false, !hand_name_.empty())) {
        std::string error;
        if (!WearHand("", "", &error)) {
          status_ = "Hand not changed: " + error;
          std::printf("%s\n", status_.c_str());  // For scripts and tests.
          std::fflush(stdout);
        }
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::BeginMenu("Second view")) {
      if (ImGui::MenuItem("None", nullptr, !second_view_)) second_view_.reset();
      for (gl::View v : {gl::View::kSide, gl::View::kViewer, gl::View::kTop, gl::View::kSigner}) {
        const std::string name(gl::ViewName(v));
        if (ImGui::MenuItem((name + " view").c_str(), nullptr, second_view_ == v)) {
          second_view_ = v;
          compare_beside_ = false;  // One second half: the view, or the letter compared.
        }
      }
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Compare with")) {
      if (ImGui::MenuItem("None", nullptr, compare_letter_ < 0 && !other_alphabet_)) {
        compare_letter_ = -1;
        other_alphabet_.reset();
      }
      if (ImGui::MenuItem("As a ghost over the hand", nullptr, !compare_beside_)) {
        compare_beside_ = false;
      }
      if (ImGui::MenuItem("Side by side", nullptr, compare_beside_)) {
        compare_beside_ = true;
        second_view_.reset();
      }
      ImGui::Separator();
      const std::string other =
          other_alphabet_ ? "The same letter in " + other_alphabet_->name : "";
      if (other_alphabet_ && ImGui::MenuItem(other.c_str(), nullptr, compare_letter_ < 0)) {
        compare_letter_ = -1;
      }
      if (ImGui::MenuItem("The same letter in another alphabet...")) asking_compare_ = true;
      ImGui::Separator();
      for (int i = 0; i < doc().letter_count(); ++i) {
        const Letter& l = doc().alphabet().letters[i];
        const LetterId id = doc().IdAt(i);
        ImGui::PushID(id);
        if (ImGui::MenuItem(l.name.c_str(), nullptr, compare_letter_ == id, l.loaded)) {
          compare_letter_ = id;
        }
        ImGui::PopID();
      }
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }
  if (!status_.empty()) ImGui::TextDisabled("   %s", status_.c_str());
  ImGui::EndMainMenuBar();
}

}  // namespace dactyl::editor
