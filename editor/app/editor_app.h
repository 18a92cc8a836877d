// SPDX-License-Identifier: MIT
// EditorApp: the editor's window contents. Owns the document, its history
// and the view state; panels (editor/panels/) draw from it and ask it for
// changes through Execute().
#ifndef DACTYL_EDITOR_APP_EDITOR_APP_H_
#define DACTYL_EDITOR_APP_EDITOR_APP_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/editor/editor_state.h"
#include "dactyl/editor/history.h"
#include "dactyl/editor/recovery.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/hand_model.h"
#include "dactyl/mesh.h"
#include "dactyl/timeline.h"

namespace dactyl::editor {

class EditorApp {
 public:
  // Loads the hand (model and meshes) from `data_dir`; false with `error`.
  bool Init(const std::string& data_dir, std::string* error);
  // Opens an alphabet folder; problems are listed, good letters editable.
  // Offers to restore a recovery left by a crash.
  void Open(const std::string& dir);
  // Opens `dir` after asking to save unsaved changes.
  void RequestOpen(const std::string& dir);
  // Writes a new alphabet into the empty folder `dir` (a copy of the
  // current one, or blank) and opens it.
  Problems CreateAlphabet(const std::string& dir, bool copy);
  // Recently opened folders, newest first.
  const std::vector<std::string>& recent() const { return recent_; }
  void Save();

  // One frame: the panels (ImGui) and the hand in the space between them.
  void Frame(int width, int height, float dt);
  // Draws the hand into the viewport rectangle; call after ImGui::Render.
  void DrawViewport(int framebuffer_width, int framebuffer_height);

  // The window is asked to close: with unsaved changes the app asks to
  // save, discard or cancel first. True when it may close now.
  bool RequestClose();
  // True once the user chose Save or Discard in the closing dialog.
  bool close_allowed() const { return close_allowed_; }

  void Execute(std::unique_ptr<Command> command);
  void Undo();
  void Redo();

  Document& doc() { return doc_; }
  History& history() { return history_; }
  EditorState& state() { return state_; }
  const Problems& problems() const { return problems_; }
  gl::Camera& camera() { return camera_; }
  // True when the letter differs from the file on disk.
  bool LetterDirty(LetterId id) const;
  bool dirty() const { return history_.IsDirty(); }
  std::string Title() const;
  // The selected letter's gesture spelled alone, for playback.
  const Timeline& letter_timeline() const { return letter_timeline_; }

  // The viewport rectangle (pixels, top-left origin) the layout leaves.
  struct Rect { float x = 0, y = 0, w = 0, h = 0; };
  Rect viewport() const { return viewport_; }

 private:
  void Recheck();
  void HandleShortcuts();
  void HandleViewportMouse();

  Document doc_;
  Alphabet saved_;  // The alphabet as last loaded or saved.
  History history_;
  EditorState state_;
  Problems problems_;
  HandModel model_;
  std::vector<Mesh> meshes_;
  std::unique_ptr<gl::HandRenderer> renderer_;
  gl::Camera camera_;
  std::vector<Transform> nodes_;
  Timeline letter_timeline_;
  std::string status_;
  Rect viewport_;
  void DrawDialogs();
  void Autosave(float dt);
  void RestoreRecovery();
  void LoadRecent();
  void SaveRecent() const;

  bool asking_new_ = false;
  bool asking_to_close_ = false;
  bool close_allowed_ = false;
  std::string pending_open_;     // A folder to open once the user answers.
  bool asking_to_open_ = false;
  std::optional<Alphabet> recovered_;  // Offered for restoring.
  bool asking_to_restore_ = false;
  Recovery recovery_{Recovery::DefaultRoot()};
  float since_autosave_ = 0;
  long changes_ = 0;        // Counts every edit, undo and redo.
  long autosaved_at_ = -1;  // changes_ at the last autosave.
  LetterId timeline_letter_ = -1;  // What letter_timeline_ was spelled from.
  long timeline_changes_ = -1;
  std::vector<std::string> recent_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_APP_EDITOR_APP_H_
