// SPDX-License-Identifier: MIT
// The frame's layout and what ties the session, the preview, the collision
// check and the camera together; the menus, dialogs, shortcuts and the
// viewport are in files of their own (editor_app.h).
#include "editor_app.h"

#include <imgui.h>
#include <imgui_internal.h>  // GetTopMostPopupModal.

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "../panels/panels.h"
#include "dactyl/app/framing.h"
#include "dactyl/app/load_report.h"
#include "dactyl/editor/problem_list.h"
#include "dactyl/gl/text_raster.h"
#include "dactyl/gl/video_writer.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"

namespace dactyl::editor {
namespace {

// What `path`'s name asks to export.
EditorApp::WordExportKind KindOf(const std::string& path) {
  if (gl::VideoCodecFor(path)) return EditorApp::WordExportKind::kVideo;
  return NamesAFrameExport(path) ? EditorApp::WordExportKind::kGif
                                 : EditorApp::WordExportKind::kGltf;
}

// The panels' sizes: fixed in a window of 1280x800 or more, shrinking with
// a smaller one (down to the least, 640x480) so that the viewport keeps
// about half the width instead of vanishing under the side panel.
constexpr float kLeftWidth = 250, kLeftShare = 0.2f;
constexpr float kRightWidth = 400, kRightShare = 0.32f;
constexpr float kBottomHeight = 220, kBottomShare = 0.3f;

// For scripts and tests, as exports are.
void Print(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

}  // namespace

EditorApp::EditorApp() {
  session_.set_on_change([this] { Recheck(); });
}

bool EditorApp::Init(const std::string& data_dir, const app::HandMeshChoice& hand) {
  data_dir_ = data_dir;
  std::optional<HandModel> model = app::LoadHandOrReport(data_dir);
  if (!model) return false;
  model_ = std::move(*model);
  std::optional<app::HandMeshes> meshes = app::LoadHandMeshesOrReport(model_, data_dir, hand);
  if (!meshes) return false;
  // The Look-alikes check's own hand, for its thread: the bundled skin, as
  // `dactyl check --confusable`'s, whatever hand is drawn (it judges the
  // alphabet, not the mesh, and its numbers do not change with the hand).
  lookalike_meshes_.segments = meshes->segments;
  lookalike_meshes_.skin =
      hand.hand.empty() ? meshes->skin : app::LoadSkinOrReport(model_, data_dir, {});
  if (!hand.hand.empty() && !lookalike_meshes_.skin) return false;
  meshes_ = std::move(meshes->segments);
  skin_ = std::move(meshes->skin);
  if (!hand.hand.empty()) hand_name_ = std::filesystem::u8path(hand.hand).filename().u8string();
  state_.segments = meshes->segments_drawn;
  renderer_ = std::make_unique<gl::HandRenderer>();
  collisions_ = std::make_unique<CollisionCheck>(model_);
  tuner_ = std::make_unique<ReleaseTuner>(model_);
  lookalike_check_ = std::make_unique<LookalikeCheck>(model_, lookalike_meshes_);
  nodes_.resize(model_.node_count());
  return app::ReportProblems(renderer_->Init(model_, meshes_, skin_ ? &*skin_ : nullptr));
}

void EditorApp::RequestOpen(const std::string& dir) {
  if (!dirty()) {
    Open(dir);
    return;
  }
  pending_open_ = dir;
  asking_to_open_ = true;
}

bool EditorApp::Open(std::string dir) {
  std::string why;
  if (!session_.Open(std::move(dir), &why)) {
    status_ = "Not opened: " + why;
    Print(status_);
    return false;
  }
  const Document& doc = session_.doc();
  const bool segments = state_.segments;  // The hand drawn is not the alphabet's.
  state_ = EditorState();
  state_.segments = segments;
  state_.Clamp(doc);
  framed_letter_ = -1;   // Letter ids start again in every document.
  compare_letter_ = -1;  // The other alphabet compared with stays.
  lookalikes_.reset();
  ++document_;  // A look-alikes check or a tuning still running is of the old one.
  if (const Letter* first = doc.FindLetter(state_.letter)) {
    state_.phase = std::max(0, first->gesture.HoldIndex());
  }
  // No check of the old alphabet outlives it, nor is its review shown
  // against the new one.
  collisions_->Open(doc.alphabet(), doc.dir());
  RebuildProblems();
  Recheck();
  word().Refresh();
  preview_.Reset();  // A new document: respell.
  asking_to_restore_ = session_.recovered().has_value();
  return true;
}

Problems EditorApp::CreateAlphabet(const std::string& dir, bool copy) {
  const Problems problems = session_.CreateAlphabet(dir, copy);
  if (!problems.HasErrors()) RequestOpen(dir);
  return problems;
}

void EditorApp::Save() {
  const Session::SaveResult saved = session_.Save();
  switch (saved.kind) {
    case Session::SaveResult::Kind::kConflict:
      AskAboutDisk(true);
      status_ = saved.status;
      return;
    case Session::SaveResult::Kind::kFailed:
      status_ = saved.status;
      problems_.Append(saved.problems);
      Print(status_);
      return;
    case Session::SaveResult::Kind::kSaved:
      status_ = saved.status;
      // Files the author did not change stay as another program left them;
      // say so, and offer to reload them.
      AskAboutDisk(false);
      return;
  }
}

void EditorApp::CheckDisk() {
  if (!asking_disk_) AskAboutDisk(false);
}

void EditorApp::AskAboutDisk(bool at_save) {
  asking_disk_ = session_.FindDiskChanges(at_save);
  if (!asking_disk_) return;
  std::string files;
  for (const AlphabetFiles::External& e : session_.disk_changes()) {
    files += (files.empty() ? "" : ", ") + e.file + (e.edited_here ? " (changed here too)" : "");
  }
  Print("changed on disk: " + files);
}

void EditorApp::Recheck() {
  // Collisions are checked again, on the worker's thread, a moment after
  // the last edit of a letter (a slider drag edits every frame; the whole
  // check takes 15 ms for 26 letters, 8–13 s for 1,000). An edit of the
  // release table alone changes nothing the check says.
  collisions_->Edited(doc().alphabet());
  since_change_ = 0;
  state_.Clamp(doc());
  if (ReferencedImagesChanged()) RebuildProblems();
}

void EditorApp::FinishCollisionCheck() {
  collisions_->Finish(doc().alphabet());
  RebuildProblems();
}

void EditorApp::RebuildProblems() {
  problems_ = CurrentProblems(session_.file_problems(), doc().alphabet(), doc().dir());
  problems_.Append(ReferenceProblems());
  problems_.Append(collisions_->problems());
}

bool EditorApp::RequestClose() {
  if (!dirty()) session_.RemoveRecovery();
  if (close_allowed_ || !dirty()) return true;
  asking_to_close_ = true;
  return false;
}

std::string EditorApp::Title() const {
  std::string title =
      "Dactyl editor — " + (doc().alphabet().name.empty() ? doc().dir() : doc().alphabet().name);
  if (dirty()) title += " *";
  return title;
}

void EditorApp::FrameLetter() {
  framed_letter_ = state_.letter;
  framed_left_ = state_.left_hand;
  const int index = doc().IndexOf(state_.letter);
  if (index < 0) return;
  const Letter& letter = doc().alphabet().letters[index];
  if (!letter.loaded || !letter.gesture.IsValid()) return;
  app::FrameHand(model_, letter.gesture.Hold(), state_.left_hand, &camera_);
}

void EditorApp::AdvancePlayback(float dt) {
  if (state_.letter != framed_letter_ || state_.left_hand != framed_left_) FrameLetter();
  preview_.Advance(doc(), state_, session_.changes(), dt);
  since_change_ += dt;
  if (collisions_->Poll() || ReferencedImagesChanged()) RebuildProblems();
  if (collisions_->due() && since_change_ > 0.3f) collisions_->Start(doc().alphabet());
  std::optional<LookalikeResult> result = lookalike_check_->Poll();
  if (result && lookalike_document_ == document_) {
    lookalikes_ = std::move(*result);
    char text[96];
    std::snprintf(text, sizeof text, "%d of %zu pairs of letters look alike", lookalikes_->flagged,
                  lookalikes_->pairs.size());
    status_ = text;
    if (!lookalikes_->pairs.empty()) {  // Closest first.
      const LookalikeResult::Pair& p = lookalikes_->pairs[0];
      std::snprintf(text, sizeof text, "; closest: %s / %s, %.1f mm", p.a.c_str(), p.b.c_str(),
                    p.likeness.distance * 1000);
      status_ += text;
      if (p.likeness.overlap >= 0) {
        std::snprintf(text, sizeof text, ", %.1f %% overlap", p.likeness.overlap * 100);
        status_ += text;
      }
    }
    std::printf("%s\n", status_.c_str());  // For scripts and tests.
    std::fflush(stdout);
  }
  std::optional<ReleaseTuner::Outcome> tuned = tuner_->Poll(doc());
  if (tuned && tuner_document_ == document_) {
    if (tuned->command) {
      Execute(std::move(tuned->command));
      history().Seal();
    }
    status_ = tuned->summary;
    std::printf("%s\n", tuned->summary.c_str());  // For scripts and tests.
    std::fflush(stdout);
  }
}

void EditorApp::CheckLookalikes() {
  if (lookalike_check_->Start(doc().alphabet())) {
    lookalike_document_ = document_;
    status_ = "Comparing the letters' holds...";
  }
}

void EditorApp::CompareLookalike(const LookalikeResult::Pair& pair) {
  const int a = doc().alphabet().FindLetter(pair.a);
  const int b = doc().alphabet().FindLetter(pair.b);
  if (a < 0 || b < 0) {
    status_ = pair.a + " or " + pair.b + " is no longer a letter: check again.";
    return;
  }
  state_.letter = doc().IdAt(a);
  state_.phase = std::max(0, doc().alphabet().letters[a].gesture.HoldIndex());
  state_.time = 0;
  state_.ShowLetter();
  compare_letter_ = doc().IdAt(b);
  compare_beside_ = false;             // The ghost over the hand.
  camera_.SetView(gl::View::kViewer);  // As the check sees them.
  FrameLetter();
}

void EditorApp::TuneSelectedRelease() {
  const Letter* letter = doc().FindLetter(state_.letter);
  if (letter != nullptr && tuner_->Start(doc(), state_.letter)) {
    tuner_document_ = document_;
    status_ = "Tuning " + letter->name + "'s release...";
  }
}

void EditorApp::Frame(int width, int height, float dt) {
  PollBrowse();
  AdvancePlayback(dt);
  DrawMenuBar();
  const float top = ImGui::GetFrameHeight();
  const float w = float(width), h = float(height);
  const float middle_h = (h - top) * 0.45f;
  const float left = std::min(kLeftWidth, w * kLeftShare);
  const float right = std::min(kRightWidth, w * kRightShare);
  const float bottom = std::min(kBottomHeight, h * kBottomShare);
  DrawAlphabetPanel(*this, ImVec2(0, top), ImVec2(left, middle_h));
  DrawGesturePanel(*this, ImVec2(0, top + middle_h), ImVec2(left, h - top - middle_h));
  DrawSidePanel(*this, ImVec2(w - right, top), ImVec2(right, h - top));
  const float center_w = w - left - right;
  DrawBottomPanel(*this, ImVec2(left, h - bottom), ImVec2(center_w * 0.55f, bottom));
  DrawProblemsPanel(*this, ImVec2(left + center_w * 0.55f, h - bottom),
                    ImVec2(center_w * 0.45f, bottom));
  viewport_ = {left, top, center_w, h - top - bottom};
  DrawViewportCaption();

  session_.Autosave(dt);
  DrawDialogs();
  // Whether a dialog stays open after this frame (not one that Esc or a
  // button just closed: a Ctrl+Q right after the Esc must quit).
  dialog_shown_ = ImGui::GetTopMostPopupModal() != nullptr;
}

Problems EditorApp::LoadWordFile(const std::string& path) {
  constexpr size_t kMaxWordFile = 64 * 1024;
  std::string text;
  Problems problems;
  if (!ReadFile(path, &text, &problems, kMaxWordFile)) {
    if (!problems.HasErrors()) problems.AddError(path, 0, "cannot be read");
    return problems;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  word().SetText(text);
  status_ = "Loaded " + path;
  return problems;
}

void EditorApp::RequestWordExport(WordExportKind kind) {
  asking_export_ = true;
  export_.kind = kind;
  export_.error.clear();
}

Problems EditorApp::ExportWord(const std::string& path, WordExportKind kind, int size, int fps,
                               bool strip, bool left) {
  const Timeline& timeline = word().spelled().timeline;
  Problems p;
  const bool frames = kind != WordExportKind::kGltf;
  if (kind == WordExportKind::kGif && KindOf(path) != kind) {
    // As dactyl render --gif: a GIF named x.png was written without a word.
    p.AddError(path, 0, "the file name must end in .gif");
  } else if (kind == WordExportKind::kVideo && KindOf(path) != kind) {
    p.AddError(path, 0, "the file name must end in .mp4 (H.264) or .webm (VP9)");
  } else if (frames) {
    FrameExportOptions options;
    options.width = options.height = size;
    options.fps = fps;
    options.strip = strip;
    options.font_path = gl::FindDefaultFont(data_dir_);
    options.camera = camera_;
    options.look.mirror = left;
    options.look.segments = state_.segments;
    p = frame_export_.Start(path, word().text(), word().spelled(), options);
  } else {
    p = ExportWordGltf(path, model_, skin_ && !state_.segments ? &*skin_ : nullptr, meshes_,
                       timeline, word().text(), left);
  }
  // A GIF or a video reports when its last frame is written (DrawViewport).
  if (p.HasErrors()) {
    std::printf("export failed: %s\n", p[0].ToString().c_str());
  } else if (!frames) {
    status_ = "Exported " + path;
    std::printf("exported %s\n", path.c_str());
  }
  std::fflush(stdout);
  return p;
}

bool EditorApp::StartWordExport(const std::string& path) {
  return !ExportWord(path, KindOf(path), 360, 25, false, state_.left_hand).HasErrors();
}

}  // namespace dactyl::editor
