// SPDX-License-Identifier: MIT
// Every modal dialog of the editor: open and new alphabet, unsaved changes (before
// closing or opening another folder), restoring a crashed session's work,
// files changed on disk (with their differences), and the word export with
// its progress. Each opens on the frame after it was asked for; Esc is
// Cancel, Enter the first button (or the field's OK). Their path fields have a Browse button
// (browse.cpp). What they decide is done by the session (editor/core session.h).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../panels/panels.h"
#include "dactyl/editor/pose_import.h"
#include "dactyl/gl/video_writer.h"
#include "dactyl/io/platform.h"
#include "editor_app.h"

namespace dactyl::editor {

bool EditorApp::BeginDialog(const char* title) {
  return ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
}
namespace {

// Where a path field starts: the folder dialogs of `folders` last used,
// else the home folder; with a slash at the end.
std::string StartFolder(EditorApp& app, const char* folders) {
  std::string folder = app.LastFolder(folders);
  if (folder.empty()) {
    folder = EnvironmentVariable("HOME");
    if (folder.empty()) folder = ".";
  }
  return folder.back() == '/' ? folder : folder + "/";
}

// A file name from the word (ASCII letters lowered, other letters such as
// ß or Č kept whole), at most about 24 bytes.
std::string FileNameOf(const std::string& word) {
  std::string name;
  for (char c : word) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (name.size() >= 24 && (u & 0xC0) != 0x80) break;  // At a character's start.
    if (u >= 0x80) {
      name += c;
    } else if (std::isalnum(u)) {
      name += static_cast<char>(std::tolower(u));
    }
  }
  return name;
}

}  // namespace

void EditorApp::DrawDialogs() {
  DrawExportDialogs();
  DrawImportPoseDialog();
  DrawSettingsDialog();
  DrawCompareAlphabetDialog();
  DrawHandDialog();
  DrawDiskDialog();
  DrawNewAlphabetDialog();
  DrawOpenDialog();
  // Asked for on an earlier frame: the restore dialog by Open(), which one
  // of the dialogs below may call.
  if (asking_to_close_) {
    ImGui::OpenPopup("Unsaved changes");
    asking_to_close_ = false;
  }
  if (asking_to_open_) {
    ImGui::OpenPopup("Open another alphabet");
    asking_to_open_ = false;
  }
  if (asking_to_restore_) {
    ImGui::OpenPopup("Restore unsaved work");
    asking_to_restore_ = false;
  }
  DrawSaveDialogs();
  DrawRestoreDialog();
}

void EditorApp::DrawOpenDialog() {
  if (asking_open_) {
    ImGui::OpenPopup("Open alphabet");
    asking_open_ = false;
  }
  if (!BeginDialog("Open alphabet")) return;
  ImGui::SetNextItemWidth(420);
  if (ImGui::IsWindowAppearing() || TakeFocus(&open_path_)) ImGui::SetKeyboardFocusHere();
  const bool enter =
      InputString("##folder", "alphabet folder", &open_path_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  BrowseButton("browse", AlphabetChooser("Open an alphabet folder"), kAlphabetFolders, &open_path_);
  if ((ImGui::Button("Open") || enter) && !open_path_.empty()) {
    RememberFolder(kAlphabetFolders, open_path_);
    RequestOpen(open_path_);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void EditorApp::DrawNewAlphabetDialog() {
  if (asking_new_) {
    ImGui::OpenPopup("New alphabet");
    asking_new_ = false;
  }
  if (!BeginDialog("New alphabet")) {
    return;
  }
  NewAlphabetFields& f = new_alphabet_;
  ImGui::SetNextItemWidth(420);
  if (ImGui::IsWindowAppearing() || TakeFocus(&f.folder)) ImGui::SetKeyboardFocusHere();
  // Enter in the field creates, as the Create button does.
  const bool enter = InputString("##folder", "path of a new, empty folder", &f.folder,
                                 ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  BrowseButton("browse", AlphabetChooser("Folder of the new alphabet"), kAlphabetFolders,
               &f.folder);
  ImGui::RadioButton("Copy of the current alphabet", &f.copy, 1);
  ImGui::RadioButton("Blank", &f.copy, 0);
  if (!f.error.empty()) ErrorText(f.error);
  if ((ImGui::Button("Create") || enter) && !f.folder.empty()) {
    const Problems p = CreateAlphabet(f.folder, f.copy == 1);
    f.error = p.HasErrors() ? p[0].ToString() : "";
    if (f.error.empty()) {
      RememberFolder(kAlphabetFolders, f.folder);
      ImGui::CloseCurrentPopup();
    } else {
      focus_field_ = &f.folder;  // Enter left the field: back to it, to type again.
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) {
    f.error.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void EditorApp::DrawSaveDialogs() {
  // Save / Discard / Cancel, then `then` when not cancelled.
  auto ask_to_save = [&](const char* title, const char* question, auto then) {
    if (!BeginDialog(title)) return;
    ImGui::Text(question, doc().alphabet().name.c_str());
    if (ImGui::Button("Save") || ConfirmKey()) {
      Save();
      if (!dirty()) then();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      session_.RemoveRecovery();
      then();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  };
  ask_to_save("Unsaved changes", "Save the changes to %s before closing?",
              [&] { close_allowed_ = true; });
  ask_to_save("Open another alphabet", "Save the changes to %s first?",
              [&] { Open(pending_open_); });
}

void EditorApp::DrawRestoreDialog() {
  if (!BeginDialog("Restore unsaved work")) {
    return;
  }
  ImGui::Text("Dactyl was closed with unsaved changes to %s.", doc().alphabet().name.c_str());
  ImGui::Text("Restore them? (They come back as edits you can undo.)");
  // Enter restores (undoable); no key discards: that takes a click.
  if (ImGui::Button("Restore") || ConfirmKey()) {
    session_.RestoreRecovery();
    status_ = "Restored the unsaved changes of the last session";
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard them")) {
    session_.DiscardRecovery();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void EditorApp::DrawDiskDialog() {
  if (asking_disk_ && !ImGui::IsPopupOpen("Changed on disk")) {
    ImGui::OpenPopup("Changed on disk");
    disk_diff_.clear();
  }
  if (!BeginDialog("Changed on disk")) {
    return;
  }
  const std::vector<AlphabetFiles::External>& changes = session_.disk_changes();
  ImGui::Text("Another program changed %s since the editor read %s:",
              changes.size() == 1 ? "this file" : "these files",
              changes.size() == 1 ? "it" : "them");
  std::vector<std::string> files;
  for (const AlphabetFiles::External& e : changes) {
    files.push_back(e.file);
    ImGui::BulletText("%s%s", e.file.c_str(), e.edited_here ? "   (you changed it too)" : "");
  }
  const bool at_save = session_.disk_at_save();
  if (at_save) {
    ImGui::TextDisabled("Nothing has been saved yet.");
  } else {
    ImGui::TextDisabled("Files you did not change are never written over by a save.");
  }
  auto close = [&](bool save_now) {
    asking_disk_ = false;
    const bool was_save = session_.disk_at_save();
    session_.EndDiskQuestion();
    ImGui::CloseCurrentPopup();
    if (save_now && was_save) Save();
  };
  if (ImGui::Button("Reload from disk")) {
    if (session_.ReloadFromDisk(files)) {
      status_ = "Reloaded from disk (Ctrl+Z takes your version back)";
    }
    close(true);
  }
  ImGui::SameLine();
  if (ImGui::Button(session_.disk_at_save() ? "Keep mine and save" : "Keep mine")) {
    session_.KeepMine(files);
    close(true);
  }
  ImGui::SameLine();
  if (ImGui::Button("Show differences")) disk_diff_ = session_.DiskDiff(files);
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) {
    close(false);
  }
  if (!disk_diff_.empty()) {
    ImGui::BeginChild("diff", ImVec2(640, 300), true, ImGuiWindowFlags_HorizontalScrollbar);
    ImGui::TextUnformatted(disk_diff_.c_str());
    ImGui::EndChild();
  }
  ImGui::EndPopup();
}

void EditorApp::DrawImportPoseDialog() {
  ImportFields& f = import_;
  if (asking_import_) {
    if (f.path.empty()) f.path = StartFolder(*this, kLandmarksFolders);
    f.error.clear();
    ImGui::OpenPopup("Import pose");
    asking_import_ = false;
  }
  if (!BeginDialog("Import pose")) return;
  const Letter* letter = doc().FindLetter(state_.letter);
  if (letter == nullptr) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  ImGui::Text("Fit letter %s, phase %d, to a photo's hand landmarks", letter->name.c_str(),
              state_.phase + 1);
  ImGui::TextDisabled(
      "(MediaPipe Hands' 21 landmarks as JSON: docs/file-formats.md, \"Hand landmarks\";\n"
      "the hand's place is kept; one undo step)");
  ImGui::SetNextItemWidth(420);
  if (ImGui::IsWindowAppearing() || TakeFocus(&f.path)) ImGui::SetKeyboardFocusHere();
  const bool enter = InputString("##file", "", &f.path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  BrowseButton("browse",
               app::FilesRequest(app::ChooserKind::kOpenFile, "Landmarks to import",
                                 "Landmarks (JSON)", {"*.json"}),
               kLandmarksFolders, &f.path);
  if (!f.error.empty()) ErrorText(f.error);
  if (ImGui::Button("Import") || enter) {
    PoseImport imported = ImportPose(doc(), state_.letter, state_.phase, model_, f.path);
    if (imported.command == nullptr) {
      f.error = imported.problems.empty() ? "nothing imported" : imported.problems[0].ToString();
      focus_field_ = &f.path;
    } else {
      Execute(std::move(imported.command));
      history().Seal();
      RememberFolder(kLandmarksFolders, f.path);
      status_ = imported.summary;
      std::printf("%s\n", imported.summary.c_str());  // For scripts and tests.
      std::fflush(stdout);
      ImGui::CloseCurrentPopup();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

namespace {

constexpr int kExportFps[] = {25, 30, 60};

// `path` with its extension replaced by `extension` (".mp4"), or added.
std::string WithExtension(const std::string& path, const char* extension) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const bool has = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has ? path.substr(0, dot) : path) + extension;
}

}  // namespace

void EditorApp::DrawExportDialogs() {
  ExportFields& f = export_;
  const bool gif = f.kind == WordExportKind::kGif;
  const bool video = f.kind == WordExportKind::kVideo;
  // One dialog a kind: each is centred when first shown with its own
  // fields (ImGui keeps a dialog where it first stood).
  const char* title = gif ? "Export word as GIF" : video ? "Export word as video" : "Export word";
  if (asking_export_) {
    // A file name from the word, in the last export's folder (else the
    // home folder), as a start.
    const std::string name = FileNameOf(word().text());
    f.left = state_.left_hand;  // As the viewport shows it; the dialog may change it.
    // A video keeps the last export's format (.mp4 or .webm).
    const bool webm = video && gl::VideoCodecFor(f.path) == gl::VideoCodec::kVp9;
    f.path = StartFolder(*this, kExportFolders) + (name.empty() ? "word" : name) +
             (gif     ? ".gif"
              : video ? (webm ? ".webm" : ".mp4")
                      : ".glb");
    ImGui::OpenPopup(title);
    asking_export_ = false;
  }
  if (BeginDialog(title)) {
    const app::PlayerState& word = preview_.word();
    ImGui::Text("Export \"%.60s\" as %s", word.text().c_str(),
                gif     ? "an animated GIF (the viewport's view)"
                : video ? "a video (the viewport's view)"
                        : "glTF 2.0");
    // The speed is the word preview's: say so, and how long it lasts.
    ImGui::Text("at the word preview's speed, %.2fx: %.1f s", word.speed(),
                word.spelled().timeline.Duration());
    ImGui::TextDisabled("(change the speed in the Word preview tab)");
    ImGui::SetNextItemWidth(420);
    if (ImGui::IsWindowAppearing() || TakeFocus(&f.path)) ImGui::SetKeyboardFocusHere();
    const bool enter = InputString("##file", "", &f.path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    BrowseButton("browse",
                 gif ? app::FilesRequest(app::ChooserKind::kSaveFile, "Export the word as GIF",
                                         "GIF", {"*.gif"})
                 : video
                     ? app::FilesRequest(app::ChooserKind::kSaveFile, "Export the word as video",
                                         "Video", {"*.mp4", "*.webm"})
                     : app::FilesRequest(app::ChooserKind::kSaveFile, "Export the word as glTF",
                                         "glTF", {"*.glb", "*.gltf"}),
                 kExportFolders, &f.path);
    ImGui::TextDisabled(gif     ? "(.gif)"
                        : video ? "(.mp4: H.264, for slides and the web; .webm: VP9)"
                                : "(.glb: one binary file; .gltf: JSON + .bin)");
    if (video) {
      // The format is the file's extension: the buttons change it.
      int format = gl::VideoCodecFor(f.path) == gl::VideoCodec::kVp9 ? 1 : 0;
      const int was = format;
      ImGui::RadioButton("MP4 (H.264)", &format, 0);
      ImGui::SameLine();
      ImGui::RadioButton("WebM (VP9)", &format, 1);
      if (format != was) f.path = WithExtension(f.path, format == 1 ? ".webm" : ".mp4");
    }
    ImGui::Checkbox("Left hand (mirrored)", &f.left);
    if (gif || video) {
      ImGui::RadioButton("240 px", &f.size, 0);
      ImGui::SameLine();
      ImGui::RadioButton("360 px", &f.size, 1);
      ImGui::SameLine();
      ImGui::RadioButton("480 px", &f.size, 2);
      for (int i = 0; i < 3; ++i) {
        if (i > 0) ImGui::SameLine();
        char label[16];
        std::snprintf(label, sizeof label, "%d fps", kExportFps[i]);
        ImGui::RadioButton(label, &f.fps, i);
      }
      ImGui::Checkbox("Letter strip across the top (as the player shows it)", &f.strip);
    }
    if (!f.error.empty()) ErrorText(f.error);
    if (ImGui::Button("Export") || enter) {
      const Problems p = ExportWord(f.path, f.kind, 240 + 120 * f.size,
                                    kExportFps[std::clamp(f.fps, 0, 2)], f.strip, f.left);
      if (p.HasErrors()) {
        f.error = p[0].ToString();
        focus_field_ = &f.path;
      } else {
        RememberFolder(kExportFolders, f.path);
        ImGui::CloseCurrentPopup();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  // A GIF or a video renders a few frames per editor frame (DrawViewport);
  // its progress is shown here, with a way out.
  if (frame_export_.running()) {
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + 12, viewport_.y + 12));
    ImGui::Begin(frame_export_.video() ? "Exporting video" : "Exporting GIF", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoCollapse);
    ImGui::Text("%s", frame_export_.path().c_str());
    char label[64];
    std::snprintf(label, sizeof label, "frame %d of %d", frame_export_.done(),
                  frame_export_.total());
    ImGui::ProgressBar(frame_export_.progress(), ImVec2(320, 0), label);
    if (ImGui::Button("Cancel export")) {
      status_ = frame_export_.video() ? "Video export cancelled" : "GIF export cancelled";
      frame_export_.Cancel();
      std::printf("%s\n", status_.c_str());  // For scripts and tests.
      std::fflush(stdout);
    }
    ImGui::End();
  }
}

}  // namespace dactyl::editor
