// SPDX-License-Identifier: MIT
#include "editor_app.h"

#include <imgui.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <glm/common.hpp>

#include "../panels/panels.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/editor/problem_list.h"
#include "dactyl/editor/text_diff.h"
#include "dactyl/editor/user_paths.h"
#include "dactyl/io/file_util.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"

namespace dactyl::editor {
namespace {

constexpr float kLeftWidth = 250;
constexpr float kRightWidth = 400;
constexpr float kBottomHeight = 220;
constexpr float kAutosaveSeconds = 20;
constexpr size_t kMaxRecent = 8;

std::string RecentFile() { return UserConfigDir() + "/recent.txt"; }

}  // namespace

bool EditorApp::Init(const std::string& data_dir, std::string* error) {
  const std::string path = DefaultHandModelPath(data_dir);
  Result<HandModel> model = LoadHandModel(path);
  if (!model.ok()) {
    *error = model.problems.ToString();
    return false;
  }
  model_ = std::move(*model.value);
  Result<std::vector<Mesh>> meshes = LoadHandMeshes(model_, path);
  if (!meshes.ok()) {
    *error = meshes.problems.ToString();
    return false;
  }
  meshes_ = std::move(*meshes.value);
  renderer_ = std::make_unique<gl::HandRenderer>();
  collisions_ = std::make_unique<CollisionCheck>(model_);
  nodes_.resize(model_.node_count());
  const Problems drawing = renderer_->Init(model_, meshes_);
  if (drawing.HasErrors()) *error = drawing.ToString();
  return !drawing.HasErrors();
}

void EditorApp::RequestOpen(const std::string& dir) {
  if (!dirty()) {
    Open(dir);
    return;
  }
  pending_open_ = dir;
  asking_to_open_ = true;
}

void EditorApp::LoadRecent() {
  recent_.clear();
  std::string text;
  Problems ignored;
  if (!ReadFile(RecentFile(), &text, &ignored)) return;
  size_t at = 0;
  while (at < text.size() && recent_.size() < kMaxRecent) {
    const size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? end : end - at);
    if (!line.empty()) recent_.push_back(line);
    if (end == std::string::npos) break;
    at = end + 1;
  }
}

void EditorApp::SaveRecent() const {
  std::string text;
  for (const std::string& r : recent_) text += r + "\n";
  if (MakeDirs(UserConfigDir())) WriteFileIfChanged(RecentFile(), text, nullptr);
}

bool EditorApp::Open(std::string dir) {  // A copy: `dir` may be an entry of recent_.
  if (const char* root = std::getenv("DACTYL_RECOVERY_DIR"); root && *root) {
    recovery_ = Recovery(root);
  }
  FileStamps stamps;
  Result<Alphabet> loaded = LoadAlphabet(dir, &stamps);
  if (!loaded.value && !doc_.dir().empty()) {
    // A folder that is missing or holds no readable manifest leaves the
    // open alphabet as it is.
    status_ = "Not opened: " + (loaded.problems.empty() ? dir : loaded.problems[0].ToString());
    std::printf("%s\n", status_.c_str());
    std::fflush(stdout);
    return false;
  }
  Alphabet alphabet = loaded.value ? std::move(*loaded.value) : Alphabet{};
  doc_ = Document(alphabet, dir);
  files_ = AlphabetFiles(doc_, std::move(stamps));
  disk_changes_.clear();
  history_ = History();
  state_ = EditorState();
  state_.Clamp(doc_);
  framed_letter_ = -1;  // Letter ids start again in every document.
  if (const Letter* first = doc_.FindLetter(state_.letter)) {
    state_.phase = std::max(0, first->gesture.HoldIndex());
  }
  // The checks of the whole alphabet are made again on every rebuild.
  file_problems_ = WithoutWholeAlphabetChecks(loaded.problems, doc_.alphabet(), dir);
  // No check of the old alphabet outlives it, nor is its review shown
  // against the new one.
  collisions_->Open(doc_.alphabet(), doc_.dir());
  RebuildProblems();
  Recheck();
  word_.Refresh();
  if (loaded.value) {
    LoadRecent();
    recent_.erase(std::remove(recent_.begin(), recent_.end(), dir), recent_.end());
    recent_.insert(recent_.begin(), dir);
    if (recent_.size() > kMaxRecent) recent_.resize(kMaxRecent);
    SaveRecent();
  }
  timeline_changes_ = -1;  // A new document: respell.
  recovered_ = recovery_.Read(dir);
  asking_to_restore_ = recovered_.has_value();
  autosaved_at_ = -1;
  return true;
}

void EditorApp::RestoreRecovery() {
  // The recovered state comes back as ordinary, undoable edits.
  const Alphabet& r = *recovered_;
  for (const Letter& letter : r.letters) {
    const int i = doc_.alphabet().FindLetter(letter.name);
    if (i < 0) {
      Execute(AddLetter(doc_.letter_count(), letter));
    } else if (doc_.alphabet().letters[i].gesture != letter.gesture) {
      Execute(ReplaceGesture(doc_.IdAt(i), doc_.alphabet().letters[i].gesture,
                             letter.gesture, "Restore " + letter.name));
    }
    history_.Seal();
  }
  for (int i = doc_.letter_count() - 1; i >= 0; --i) {
    if (r.FindLetter(doc_.alphabet().letters[i].name) < 0) {
      Execute(DeleteLetter(doc_, doc_.IdAt(i)));
      history_.Seal();
    }
  }
  const ReleaseTable current = doc_.alphabet().release_table;
  for (const auto& [from, to] : current.skipped_pairs()) {
    if (!r.release_table.IsSkipped(from, to)) Execute(SetReleaseSkip(from, to, true, false));
  }
  for (const auto& [from, to] : r.release_table.skipped_pairs()) {
    if (!current.IsSkipped(from, to)) Execute(SetReleaseSkip(from, to, false, true));
  }
  history_.Seal();
  recovered_.reset();
  status_ = "Restored the unsaved changes of the last session";
}

void EditorApp::Autosave(float dt) {
  static const float interval = [] {
    const char* env = std::getenv("DACTYL_AUTOSAVE_SECONDS");  // For tests.
    const float v = env ? std::strtof(env, nullptr) : 0.f;
    return v > 0 ? v : kAutosaveSeconds;
  }();
  since_autosave_ += dt;
  if (since_autosave_ < interval) return;
  since_autosave_ = 0;
  if (!dirty() || changes_ == autosaved_at_) return;
  if (!recovery_.Write(doc_.dir(), doc_.alphabet()).HasErrors()) {
    autosaved_at_ = changes_;
  }
}

void EditorApp::Recheck() {
  // Collisions are checked again, on the worker's thread, a moment after
  // the last edit of a letter (a slider drag edits every frame; the whole
  // check takes 15 ms for 26 letters, 8–13 s for 1,000). An edit of the
  // release table alone changes nothing the check says.
  collisions_->Edited(doc_.alphabet());
  since_change_ = 0;
  state_.Clamp(doc_);
}

void EditorApp::FinishCollisionCheck() {
  collisions_->Finish(doc_.alphabet());
  RebuildProblems();
}

void EditorApp::RebuildProblems() {
  problems_ = CurrentProblems(file_problems_, doc_.alphabet(), doc_.dir());
  problems_.Append(collisions_->problems());
}

bool EditorApp::LoadWordFile(const std::string& path, std::string* error) {
  constexpr size_t kMaxWordFile = 64 * 1024;
  std::string text;
  Problems problems;
  if (!ReadFile(path, &text, &problems, kMaxWordFile)) {
    *error = problems.empty() ? path + ": cannot be read" : problems[0].ToString();
    return false;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  word_.SetText(text);
  status_ = "Loaded " + path;
  return true;
}

void EditorApp::Save() {
  const AlphabetFiles::Outcome out = files_.Save(doc_, false);
  if (!out.conflicts.empty()) {
    AskAboutDisk(true);
    status_ = "Not saved yet: " + out.conflicts[0] + " changed on disk";
    return;
  }
  std::string written;
  for (const std::string& f : out.written) written += (written.empty() ? "" : ", ") + f;
  if (out.problems.HasErrors()) {
    status_ = "Not all saved: " + out.problems[0].ToString() +
              (written.empty() ? "" : " (written: " + written + ")");
    file_problems_.Append(out.problems);
    problems_.Append(out.problems);
    std::printf("%s\n", status_.c_str());
    std::fflush(stdout);
    return;
  }
  history_.MarkSaved();
  recovery_.Remove(doc_.dir());
  status_ = written.empty() ? "Nothing changed to save" : "Saved " + written;
  // Files the author did not change stay as another program left them;
  // say so, and offer to reload them.
  AskAboutDisk(false);
}

void EditorApp::CheckDisk() {
  if (!asking_disk_) AskAboutDisk(false);
}

void EditorApp::AskAboutDisk(bool at_save) {
  disk_changes_ = files_.ChangedOnDisk(doc_);
  asking_disk_ = !disk_changes_.empty();
  disk_at_save_ = at_save && asking_disk_;
  if (!asking_disk_) return;
  // Also for scripts and tests, as exports are.
  std::string files;
  for (const AlphabetFiles::External& e : disk_changes_) {
    files += (files.empty() ? "" : ", ") + e.file + (e.edited_here ? " (changed here too)" : "");
  }
  std::printf("changed on disk: %s\n", files.c_str());
  std::fflush(stdout);
}

void EditorApp::DrawDiskDialog() {
  if (asking_disk_ && !ImGui::IsPopupOpen("Changed on disk")) {
    ImGui::OpenPopup("Changed on disk");
    disk_diff_.clear();
  }
  if (!ImGui::BeginPopupModal("Changed on disk", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return;
  }
  ImGui::Text("Another program changed %s since the editor read %s:",
              disk_changes_.size() == 1 ? "this file" : "these files",
              disk_changes_.size() == 1 ? "it" : "them");
  std::vector<std::string> files;
  for (const AlphabetFiles::External& e : disk_changes_) {
    files.push_back(e.file);
    ImGui::BulletText("%s%s", e.file.c_str(),
                      e.edited_here ? "   (you changed it too)" : "");
  }
  if (disk_at_save_) {
    ImGui::TextDisabled("Nothing has been saved yet.");
  } else {
    ImGui::TextDisabled("Files you did not change are never written over by a save.");
  }
  auto close = [&](bool save_now) {
    asking_disk_ = false;
    const bool was_save = disk_at_save_;
    disk_at_save_ = false;
    ImGui::CloseCurrentPopup();
    if (save_now && was_save) Save();
  };
  if (ImGui::Button("Reload from disk")) {
    FileStamps stamps;
    Result<Alphabet> disk = LoadAlphabet(doc_.dir(), &stamps);
    if (disk.value) {
      std::vector<std::unique_ptr<Command>> reload =
          files_.Reload(doc_, files, *disk.value, stamps);
      if (!reload.empty()) {
        Execute(Composite(std::move(reload), "Reload from disk"));
        history_.Seal();
      }
      status_ = "Reloaded from disk (Ctrl+Z takes your version back)";
    }
    close(true);
  }
  ImGui::SameLine();
  if (ImGui::Button(disk_at_save_ ? "Keep mine and save" : "Keep mine")) {
    files_.KeepMine(doc_, files);
    close(true);
  }
  ImGui::SameLine();
  if (ImGui::Button("Show differences")) {
    disk_diff_.clear();
    for (const std::string& f : files) {
      disk_diff_ += "=== " + f + " (- yours, + on disk)\n" +
                    LineDiff(files_.OursText(doc_, f), files_.DiskText(doc_, f));
    }
  }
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

void EditorApp::Execute(std::unique_ptr<Command> command) {
  history_.Execute(doc_, std::move(command));
  ++changes_;
  Recheck();
}

void EditorApp::Undo() {
  if (history_.Undo(doc_)) {
    ++changes_;
    Recheck();
  }
}

void EditorApp::Redo() {
  if (history_.Redo(doc_)) {
    ++changes_;
    Recheck();
  }
}

bool EditorApp::RequestClose() {
  if (!dirty()) recovery_.Remove(doc_.dir());
  if (close_allowed_ || !dirty()) return true;
  asking_to_close_ = true;
  return false;
}

bool EditorApp::LetterDirty(LetterId id) const {
  const Letter* letter = doc_.FindLetter(id);
  return letter != nullptr && files_.LetterEdited(*letter);
}

std::string EditorApp::Title() const {
  std::string title = "Dactyl editor — " +
                      (doc_.alphabet().name.empty() ? doc_.dir() : doc_.alphabet().name);
  if (dirty()) title += " *";
  return title;
}

void EditorApp::FrameLetter() {
  framed_letter_ = state_.letter;
  framed_left_ = state_.left_hand;
  const int index = doc_.IndexOf(state_.letter);
  if (index < 0) return;
  const Letter& letter = doc_.alphabet().letters[index];
  if (!letter.loaded || !letter.gesture.IsValid()) return;
  std::vector<Transform> nodes(model_.node_count());
  ComputeForwardKinematics(model_, letter.gesture.Hold(), nodes.data(), model_.node_count());
  constexpr float kFar = 1e9f;
  glm::vec3 lo(kFar), hi(-kFar);
  for (const CollisionCapsule& c : review().collisions().capsules()) {
    if (model_.nodes()[c.node].parent < 0) continue;  // The forearm.
    for (const Vec3& end : {nodes[c.node].Apply(c.a), nodes[c.node].Apply(c.b)}) {
      lo = glm::min(lo, glm::vec3(end.x, end.y, end.z));
      hi = glm::max(hi, glm::vec3(end.x, end.y, end.z));
    }
  }
  if (lo.x > hi.x) return;  // No capsules.
  glm::vec3 centre = (lo + hi) * 0.5f;
  if (state_.left_hand) centre.x = -centre.x;  // Mirrored as it is drawn.
  camera_.set_target(centre);
}

void EditorApp::AdvancePlayback(float dt) {
  if (state_.letter != framed_letter_ || state_.left_hand != framed_left_) FrameLetter();
  // The selected letter, respelled only when the letter or the document
  // changed.
  if (state_.letter != timeline_letter_ || changes_ != timeline_changes_) {
    const int index = doc_.IndexOf(state_.letter);
    letter_timeline_ = index >= 0 ? SpellLetters({index}, doc_.alphabet()).timeline
                                  : Timeline{};
    timeline_letter_ = state_.letter;
    timeline_changes_ = changes_;
  }
  if (state_.workspace == Workspace::kLetter && state_.playing) {
    state_.time += dt * state_.speed;
    if (state_.time > letter_timeline_.Duration()) {
      state_.time = state_.loop ? 0 : letter_timeline_.Duration();
      state_.playing = state_.loop;
    }
  }
  // The word preview follows every edit at once.
  if (changes_ != word_changes_) {
    word_.Refresh();
    word_changes_ = changes_;
  }
  // The word plays while its tab is open, whatever the viewport shows (its
  // strip and clock are in that tab).
  if (state_.word_tab) {
    word_.Advance(dt);
    if (word_.finished() && state_.word_loop && !word_.paused()) {
      word_end_wait_ += dt;
      if (word_end_wait_ > 0.8f) {
        word_.Restart();
        word_end_wait_ = 0;
      }
    }
  }
  // The release-table cell's transition, looped with a short rest.
  const TransitionKey key{state_.release_from, state_.release_to, state_.through_release,
                          changes_};
  if (!(key == transition_key_)) {
    const int from = doc_.IndexOf(key.from), to = doc_.IndexOf(key.to);
    SpellOptions options;
    options.releases = key.through ? SpellOptions::Releases::kAlwaysPlay
                                   : SpellOptions::Releases::kAlwaysSkip;
    const bool ok = from >= 0 && to >= 0 && doc_.alphabet().letters[from].loaded &&
                    doc_.alphabet().letters[to].loaded;
    transition_timeline_ =
        ok ? SpellLetters({from, to}, doc_.alphabet(), options).timeline : Timeline{};
    // Played from the first letter's hold to the second's.
    transition_start_ = ok ? transition_timeline_.letters[0].hold_start : 0;
    transition_span_ = ok ? transition_timeline_.letters[1].hold_end - transition_start_ : 0;
    if (!(key.from == transition_key_.from && key.to == transition_key_.to)) {
      state_.transition_time = 0;
    }
    transition_key_ = key;
  }
  if (state_.release_tab && state_.transition_playing) {
    state_.transition_time += dt * state_.speed;
    if (state_.transition_time > transition_span_ + 0.5f) {
      state_.transition_time = 0;
    }
  }
  since_change_ += dt;
  if (collisions_->Poll()) RebuildProblems();
  if (collisions_->due() && since_change_ > 0.3f) collisions_->Start(doc_.alphabet());
}

Workspace EditorApp::ShownWorkspace() const {
  // The release workspace shows the letter until a cell is chosen.
  return state_.workspace == Workspace::kRelease && transition_timeline_.keys.empty()
             ? Workspace::kLetter
             : state_.workspace;
}

std::string EditorApp::ViewportCaption() const {
  char text[200];
  switch (ShownWorkspace()) {
    case Workspace::kWord:
      std::snprintf(text, sizeof text, "Word preview: \"%.40s%s\", %.2f s", word_.text().c_str(),
                    word_.text().size() > 40 ? "..." : "", word_.time());
      return text;
    case Workspace::kRelease: {
      const Letter* from = doc_.FindLetter(state_.release_from);
      const Letter* to = doc_.FindLetter(state_.release_to);
      if (from == nullptr || to == nullptr) break;
      std::snprintf(text, sizeof text, "Transition %s -> %s, %s, %.2f s", from->name.c_str(),
                    to->name.c_str(),
                    state_.through_release ? "through the release" : "release skipped",
                    state_.transition_time);
      return text;
    }
    case Workspace::kLetter:
      break;
  }
  const Letter* letter = doc_.FindLetter(state_.letter);
  if (letter == nullptr) return "No letter";
  if (state_.playing || state_.time > 0) {
    std::snprintf(text, sizeof text, "Letter %s, playing, %.2f s", letter->name.c_str(),
                  state_.time);
  } else {
    const int hold = letter->gesture.HoldIndex();
    const int last = static_cast<int>(letter->gesture.phases.size()) - 1;
    std::snprintf(text, sizeof text, "Letter %s, phase %d%s", letter->name.c_str(),
                  state_.phase + 1,
                  state_.phase == hold ? " (hold)" : state_.phase == last ? " (release)" : "");
  }
  return text;
}

void EditorApp::Frame(int width, int height, float dt) {
  AdvancePlayback(dt);

  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::BeginMenu("Open recent", !recent_.empty())) {
        // Opening changes recent_: the chosen entry is copied, and the loop
        // ends there.
        for (size_t i = 0; i < recent_.size(); ++i) {
          if (ImGui::MenuItem(recent_[i].c_str())) {
            const std::string chosen = recent_[i];
            RequestOpen(chosen);
            break;
          }
        }
        ImGui::EndMenu();
      }
      static char path[1024] = "";
      ImGui::SetNextItemWidth(280);
      if (ImGui::InputTextWithHint("##open", "alphabet folder, Enter to open", path,
                                   sizeof path, ImGuiInputTextFlags_EnterReturnsTrue)) {
        RequestOpen(path);
        ImGui::CloseCurrentPopup();
      }
      ImGui::TextDisabled("(or drop a folder or gesture file on the window)");
      if (ImGui::MenuItem("New alphabet...")) asking_new_ = true;
      if (ImGui::MenuItem("Save", "Ctrl+S", false, dirty())) Save();
      ImGui::Separator();
      const bool word = !word_.spelled().timeline.letters.empty();
      if (ImGui::MenuItem("Export word as glTF...", nullptr, false, word)) RequestWordExport(false);
      if (ImGui::MenuItem("Export word as GIF...", nullptr, false, word && !gif_.running())) {
        RequestWordExport(true);
      }
      if (!word) ImGui::TextDisabled("(type a word in the Word preview tab first)");
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      const std::string undo = "Undo " + history_.UndoLabel();
      const std::string redo = "Redo " + history_.RedoLabel();
      if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, history_.CanUndo())) Undo();
      if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, history_.CanRedo())) Redo();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      for (gl::View v : {gl::View::kViewer, gl::View::kSigner, gl::View::kSide,
                         gl::View::kTop}) {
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
      ImGui::EndMenu();
    }
    if (!status_.empty()) ImGui::TextDisabled("   %s", status_.c_str());
    ImGui::EndMainMenuBar();
  }
  const float top = ImGui::GetFrameHeight();
  const float w = float(width), h = float(height);
  const float middle_h = (h - top) * 0.45f;
  DrawAlphabetPanel(*this, ImVec2(0, top), ImVec2(kLeftWidth, middle_h));
  DrawGesturePanel(*this, ImVec2(0, top + middle_h), ImVec2(kLeftWidth, h - top - middle_h));
  DrawSidePanel(*this, ImVec2(w - kRightWidth, top), ImVec2(kRightWidth, h - top));
  const float center_w = w - kLeftWidth - kRightWidth;
  DrawBottomPanel(*this, ImVec2(kLeftWidth, h - kBottomHeight),
                  ImVec2(center_w * 0.55f, kBottomHeight));
  DrawProblemsPanel(*this, ImVec2(kLeftWidth + center_w * 0.55f, h - kBottomHeight),
                    ImVec2(center_w * 0.45f, kBottomHeight));
  viewport_ = {kLeftWidth, top, center_w, h - top - kBottomHeight};
  // What the viewport plays, in its top-left corner.
  {
    const std::string caption = ViewportCaption();
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImVec2 at(viewport_.x + 10, viewport_.y + 8);
    const ImVec2 size = ImGui::CalcTextSize(caption.c_str());
    draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                        IM_COL32(255, 255, 255, 190), 3);
    draw->AddText(at, IM_COL32(30, 32, 36, 255), caption.c_str());
  }

  Autosave(dt);
  DrawDialogs();
}

Problems EditorApp::CreateAlphabet(const std::string& dir, bool copy) {
  Problems problems;
  struct stat st;
  if (stat(JoinPath(dir, kManifestFileName).c_str(), &st) == 0) {
    problems.AddError(dir, 0, "already holds an alphabet; choose an empty folder");
    return problems;
  }
  Alphabet alphabet;
  if (copy) {
    alphabet = doc_.alphabet();
    alphabet.name = "Copy of " + alphabet.name;
  } else {
    alphabet.name = "New alphabet";
    alphabet.timing = doc_.alphabet().timing;
  }
  if (!MakeDirs(dir)) {
    problems.AddError(dir, 0, "cannot create the folder");
    return problems;
  }
  problems = SaveAlphabet(dir, alphabet);
  if (!problems.HasErrors()) RequestOpen(dir);
  return problems;
}

void EditorApp::RequestWordExport(bool gif) {
  asking_export_ = true;
  export_gif_ = gif;
  export_error_.clear();
}

Problems EditorApp::ExportWord(const std::string& path, bool gif, int gif_size, bool left) {
  const Timeline& timeline = word_.spelled().timeline;
  const Problems p = gif ? gif_.Start(path, timeline, gif_size, 25, camera_, left)
                         : ExportWordGltf(path, model_, meshes_, timeline, word_.text(), left);
  // A GIF reports when its last frame is written (DrawViewport).
  if (p.HasErrors()) {
    std::printf("export failed: %s\n", p[0].ToString().c_str());
  } else if (!gif) {
    status_ = "Exported " + path;
    std::printf("exported %s\n", path.c_str());
  }
  std::fflush(stdout);
  return p;
}

bool EditorApp::StartWordExport(const std::string& path) {
  const bool gif = path.size() > 4 && path.compare(path.size() - 4, 4, ".gif") == 0;
  return !ExportWord(path, gif, 360, state_.left_hand).HasErrors();
}

void EditorApp::DrawExportDialogs() {
  static char path[1024] = "";
  static bool left = false;
  static int size = 1;  // 240, 360, 480 pixels.
  if (asking_export_) {
    // A file name from the word (ASCII letters lowered, other letters such
    // as ß or Č kept whole), in the home folder, as a start.
    std::string name;
    for (char c : word_.text()) {
      const unsigned char u = static_cast<unsigned char>(c);
      if (name.size() >= 24 && (u & 0xC0) != 0x80) break;  // At a character's start.
      if (u >= 0x80) {
        name += c;
      } else if (std::isalnum(u)) {
        name += static_cast<char>(std::tolower(u));
      }
    }
    left = state_.left_hand;  // As the viewport shows it; the dialog may change it.
    const char* home = std::getenv("HOME");
    std::snprintf(path, sizeof path, "%s/%s.%s", home ? home : ".",
                  name.empty() ? "word" : name.c_str(), export_gif_ ? "gif" : "glb");
    ImGui::OpenPopup("Export word");
    asking_export_ = false;
  }
  if (ImGui::BeginPopupModal("Export word", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Export \"%.60s\" as %s", word_.text().c_str(),
                export_gif_ ? "an animated GIF (the viewport's view)" : "glTF 2.0");
    // The speed is the word preview's: say so, and how long it lasts.
    ImGui::Text("at the word preview's speed, %.2fx: %.1f s", word_.speed(),
                word_.spelled().timeline.Duration());
    ImGui::TextDisabled("(change the speed in the Word preview tab)");
    ImGui::SetNextItemWidth(420);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("file", path, sizeof path,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::TextDisabled(export_gif_ ? "(.gif)" : "(.glb: one binary file; .gltf: JSON + .bin)");
    ImGui::Checkbox("Left hand (mirrored)", &left);
    if (export_gif_) {
      ImGui::RadioButton("240 px", &size, 0);
      ImGui::SameLine();
      ImGui::RadioButton("360 px", &size, 1);
      ImGui::SameLine();
      ImGui::RadioButton("480 px", &size, 2);
    }
    if (!export_error_.empty()) {
      ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", export_error_.c_str());
    }
    if (ImGui::Button("Export") || enter) {
      const Problems p = ExportWord(path, export_gif_, 240 + 120 * size, left);
      if (p.HasErrors()) {
        export_error_ = p[0].ToString();
      } else {
        ImGui::CloseCurrentPopup();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || CancelKey()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  // The GIF renders a few frames per editor frame (DrawViewport); its
  // progress is shown here, with a way out.
  if (gif_.running()) {
    ImGui::SetNextWindowPos(ImVec2(viewport_.x + 12, viewport_.y + 12));
    ImGui::Begin("Exporting GIF", nullptr,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoCollapse);
    ImGui::Text("%s", gif_.path().c_str());
    char label[64];
    std::snprintf(label, sizeof label, "frame %d of %d", gif_.done(), gif_.total());
    ImGui::ProgressBar(gif_.progress(), ImVec2(320, 0), label);
    if (ImGui::Button("Cancel export")) {
      gif_.Cancel();
      status_ = "GIF export cancelled";
    }
    ImGui::End();
  }
}

void EditorApp::DrawDialogs() {
  DrawExportDialogs();
  DrawDiskDialog();
  if (asking_new_) {
    ImGui::OpenPopup("New alphabet");
    asking_new_ = false;
  }
  if (ImGui::BeginPopupModal("New alphabet", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    static char folder[1024] = "";
    static int copy = 1;
    static std::string error;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    // Enter in the field creates, as the Create button does.
    const bool enter = ImGui::InputTextWithHint("folder", "path of a new, empty folder", folder,
                                                sizeof folder,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::RadioButton("Copy of the current alphabet", &copy, 1);
    ImGui::RadioButton("Blank", &copy, 0);
    if (!error.empty()) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", error.c_str());
    if ((ImGui::Button("Create") || enter) && folder[0] != '\0') {
      const Problems p = CreateAlphabet(folder, copy == 1);
      error = p.HasErrors() ? p[0].ToString() : "";
      if (error.empty()) ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || CancelKey()) {
      error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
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
  // Save / Discard / Cancel, then `then` when not cancelled.
  auto ask_to_save = [&](const char* title, const char* question, auto then) {
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text(question, doc_.alphabet().name.c_str());
    if (ImGui::Button("Save")) {
      Save();
      if (!dirty()) then();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      recovery_.Remove(doc_.dir());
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
  if (ImGui::BeginPopupModal("Restore unsaved work", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Dactyl was closed with unsaved changes to %s.",
                doc_.alphabet().name.c_str());
    ImGui::Text("Restore them? (They come back as edits you can undo.)");
    if (ImGui::Button("Restore")) {
      RestoreRecovery();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard them")) {
      recovery_.Remove(doc_.dir());
      recovered_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void EditorApp::DrawViewport(int fb_width, int fb_height) {
  if (gif_.running()) {
    const std::string path = gif_.path();
    const int total = gif_.total();
    const Problems p = gif_.Step(model_, *renderer_, 3);
    if (p.HasErrors()) {
      status_ = "GIF not written: " + p[0].ToString();
    } else if (!gif_.running()) {
      status_ = "Exported " + path + " (" + std::to_string(total) + " frames)";
    }
    if (p.HasErrors() || !gif_.running()) {
      std::printf("%s\n", status_.c_str());
      std::fflush(stdout);
    }
  }
  Phase pose;
  const Letter* letter = doc_.FindLetter(state_.letter);
  const Workspace shown = ShownWorkspace();
  switch (shown) {
    case Workspace::kWord:
      word_.Sample(&pose);
      break;
    case Workspace::kRelease:
      SampleTimeline(transition_timeline_,
                     transition_start_ + std::min(state_.transition_time, transition_span_),
                     &pose);
      break;
    case Workspace::kLetter:
      if (state_.playing || state_.time > 0) {
        SampleTimeline(letter_timeline_, state_.time, &pose);
      } else if (letter != nullptr && letter->loaded && !letter->gesture.phases.empty()) {
        pose = letter->gesture.phases[state_.phase];
      }
      break;
  }
  ComputeForwardKinematics(model_, pose, nodes_.data(), model_.node_count());
  renderer_->ClearTints();
  if (state_.hovered_dof >= 0 && shown == Workspace::kLetter) {
    for (int i = 0; i < model_.node_count(); ++i) {
      for (const Channel& c : model_.nodes()[i].channels) {
        if (c.dof == state_.hovered_dof) renderer_->SetTint(i, {0.2f, 0.55f, 1.f, 0.6f});
      }
    }
  }
  // Parts passing through each other are red, whatever is playing.
  review().collisions().Check(nodes_.data(), kDefaultCollisionTolerance, &contacts_);
  for (const Contact& c : contacts_) {
    for (int capsule : {c.capsule_a, c.capsule_b}) {
      renderer_->SetTint(review().collisions().capsules()[capsule].node,
                         {0.95f, 0.12f, 0.08f, 0.75f});
    }
  }
  // The viewport in framebuffer pixels, GL's bottom-left origin.
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const int x = int(viewport_.x * scale.x);
  const int w = int(viewport_.w * scale.x);
  const int h = int(viewport_.h * scale.y);
  const int y = fb_height - int((viewport_.y + viewport_.h) * scale.y);
  if (w <= 0 || h <= 0 || x + w > fb_width) return;
  gl::RenderOptions options;
  options.skeleton = options.joint_axes = state_.skeleton;
  options.mirror = state_.left_hand;
  renderer_->DrawInto(nodes_.data(), camera_, x, y, w, h, options);
  const bool still = shown == Workspace::kLetter && !state_.playing && state_.time <= 0;
  if (state_.ghosts && still && letter != nullptr && letter->loaded) {
    renderer_->ClearTints();
    gl::RenderOptions ghost;
    ghost.opacity = 0.3f;
    ghost.mirror = state_.left_hand;
    for (int p : {state_.phase - 1, state_.phase + 1}) {
      if (p < 0 || p >= static_cast<int>(letter->gesture.phases.size())) continue;
      ComputeForwardKinematics(model_, letter->gesture.phases[p], nodes_.data(),
                               model_.node_count());
      renderer_->DrawInto(nodes_.data(), camera_, x, y, w, h, ghost);
    }
  }
}

}  // namespace dactyl::editor
