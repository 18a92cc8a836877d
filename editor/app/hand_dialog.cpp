// SPDX-License-Identifier: MIT
// View -> Hand mesh -> A rigged hand...: a glTF hand with a skin, and the
// mapping file that says which of its joints is which of our nodes, worn
// instead of the bundled skin (as the programs' --hand and --hand-map);
// View -> Hand mesh -> The bundled hand goes back.
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "../panels/panels.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/gltf_skin_io.h"
#include "editor_app.h"

namespace dactyl::editor {
namespace {

std::string FirstProblem(const Problems& problems, const std::string& path) {
  return problems.empty() ? "cannot read " + path : problems[0].ToString();
}

}  // namespace

bool EditorApp::WearHand(const std::string& hand, const std::string& hand_map, std::string* error) {
  if (frame_export_.running()) {
    *error = "an export is being written: the hand changes once it is done or cancelled";
    return false;
  }
  std::optional<HandMap> map;
  if (!hand_map.empty()) {
    Result<HandMap> loaded = LoadHandMap(hand_map);
    if (!loaded.ok()) {
      *error = FirstProblem(loaded.problems, hand_map);
      return false;
    }
    map = std::move(*loaded.value);
  }
  const std::string path = hand.empty() ? DefaultHandSkinPath(data_dir_) : hand;
  Result<Skin> skin = LoadGltfSkin(path, model_, map ? &*map : nullptr);
  if (!skin.ok()) {
    *error = FirstProblem(skin.problems, path);
    return false;
  }
  // A renderer of its own for the new skin: the old one keeps drawing
  // until this one is ready, and is dropped (with its GL buffers) then.
  auto renderer = std::make_unique<gl::HandRenderer>();
  const Problems p = renderer->Init(model_, meshes_, &*skin.value);
  if (p.HasErrors()) {
    *error = p[0].ToString();
    return false;
  }
  renderer_ = std::move(renderer);
  skin_ = std::move(*skin.value);
  hand_name_ = hand.empty() ? "" : std::filesystem::u8path(hand).filename().u8string();
  state_.segments = false;
  status_ = "Hand mesh: " + (hand.empty() ? std::string("the bundled hand") : hand) + " (" +
            std::to_string(skin_->vertex_count()) + " vertices, " +
            std::to_string(skin_->joint_count()) + " joints)";
  std::printf("%s\n", status_.c_str());  // For scripts and tests.
  std::fflush(stdout);
  return true;
}

void EditorApp::DrawHandDialog() {
  HandFields& f = hand_;
  if (asking_hand_) {
    f.error.clear();
    ImGui::OpenPopup("A rigged hand");
    asking_hand_ = false;
  }
  if (!BeginDialog("A rigged hand")) return;
  ImGui::TextDisabled(
      "A glTF 2.0 hand with a skin (.glb or .gltf), and the mapping file that says\n"
      "which of its joints is which of Dactyl's (docs/file-formats.md; none when\n"
      "its joints have Dactyl's names). It is drawn and exported instead of the\n"
      "bundled hand; the letters are not changed.");
  const auto request = [](const char* title, const char* name, const char* pattern) {
    return app::FilesRequest(app::ChooserKind::kOpenFile, title, name, {pattern});
  };
  ImGui::SetNextItemWidth(420);
  if (ImGui::IsWindowAppearing() || TakeFocus(&f.hand)) ImGui::SetKeyboardFocusHere();
  bool enter =
      InputString("##hand", "rigged hand (.glb)", &f.hand, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  BrowseButton("browse hand", request("A rigged hand", "glTF files", "*.gl[bt]*"), kHandFolders,
               &f.hand);
  ImGui::SetNextItemWidth(420);
  if (TakeFocus(&f.hand_map)) ImGui::SetKeyboardFocusHere();
  enter |= InputString("##map", "its mapping file (.json; optional)", &f.hand_map,
                       ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  BrowseButton("browse map", request("Its mapping file", "Mapping files", "*.json"), kHandFolders,
               &f.hand_map);
  if (!f.error.empty()) ErrorText(f.error);
  if ((ImGui::Button("Wear it") || enter) && !f.hand.empty()) {
    if (WearHand(f.hand, f.hand_map, &f.error)) {
      RememberFolder(kHandFolders, f.hand);
      ImGui::CloseCurrentPopup();
    } else {
      focus_field_ = &f.hand;  // Enter left the field: back to it, to type again.
      std::printf("Hand not changed: %s\n", f.error.c_str());  // For scripts and tests.
      std::fflush(stdout);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace dactyl::editor
