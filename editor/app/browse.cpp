// SPDX-License-Identifier: MIT
// The "Browse..." buttons beside the path fields: the desktop's file
// chooser (app::FileChooser) opens in the folder that kind of dialog last
// used and puts the chosen path into the field; the field takes the
// keyboard back, so that Enter confirms it (or what it held, when the
// chooser was cancelled). The author can still type a path instead.
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "editor_app.h"

namespace dactyl::editor {
namespace {

bool IsFolder(const std::string& path) {
  std::error_code error;
  return !path.empty() && std::filesystem::is_directory(std::filesystem::u8path(path), error);
}

// Where a chooser for `field` starts: the folder it names when it ends in
// a slash, else the folder its path is in; empty when that is no folder.
std::string FolderOfField(const std::string& field) {
  if (!field.empty() && field.back() == '/' && IsFolder(field)) return field;
  const std::string folder = std::filesystem::u8path(field).parent_path().u8string();
  return IsFolder(folder) ? folder : "";
}

}  // namespace

app::ChooserRequest EditorApp::AlphabetChooser(const char* title) const {
  app::ChooserRequest request;
  request.kind = app::ChooserKind::kOpenFolder;
  request.title = title;
  // Beside the open alphabet, when no alphabet dialog was used yet.
  request.folder = std::filesystem::u8path(doc().dir()).parent_path().u8string();
  return request;
}

bool EditorApp::BrowseButton(const char* id, app::ChooserRequest request, const char* folders,
                             std::string* field, std::function<void()> then) {
  ImGui::PushID(id);
  const bool unavailable = !chooser_.why().empty();
  ImGui::BeginDisabled(unavailable || chooser_.showing());
  const bool clicked = ImGui::Button("Browse...");
  ImGui::EndDisabled();
  if (unavailable && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("%s", chooser_.why().c_str());
  }
  ImGui::PopID();
  if (!clicked) return false;
  // The field's own folder first (the author may have typed one), then the
  // one this kind of dialog last used, then the caller's.
  std::string start = FolderOfField(*field);
  if (start.empty()) start = last_folders_.Get(folders);
  if (!start.empty()) request.folder = start;
  if (request.kind == app::ChooserKind::kSaveFile && !field->empty() && field->back() != '/') {
    request.file_name = std::filesystem::u8path(*field).filename().u8string();
  }
  if (!chooser_.Show(request)) {
    status_ = chooser_.why().empty() ? "A file chooser is open already" : chooser_.why();
    std::printf("browse: %s\n", status_.c_str());  // For scripts and tests.
    std::fflush(stdout);
    return false;
  }
  browsing_ = {field, folders, std::move(then)};
  return true;
}

void EditorApp::PollBrowse() {
  const std::optional<std::string> chosen = chooser_.Poll();
  if (!chosen) return;
  Browsing done = std::move(browsing_);
  browsing_ = {};
  focus_field_ = done.field;  // Chosen or not, the keyboard is back in the field.
  if (chosen->empty() || done.field == nullptr) {
    std::printf("browse: cancelled\n");
  } else {
    *done.field = *chosen;
    last_folders_.Remember(done.folders, *chosen);
    std::printf("browse: chose %s\n", chosen->c_str());
    if (done.then) done.then();
  }
  std::fflush(stdout);
}

bool EditorApp::TakeFocus(const std::string* field) {
  if (focus_field_ != field) return false;
  focus_field_ = nullptr;
  return true;
}

}  // namespace dactyl::editor
