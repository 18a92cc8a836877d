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

#include "dactyl/editor/alphabet_files.h"
#include "dactyl/editor/editor_state.h"
#include "dactyl/editor/history.h"
#include "dactyl/editor/recovery.h"
#include "dactyl/editor/collision_check.h"
#include "dactyl/editor/release_review.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/motion/timeline.h"
#include "dactyl/app/player_state.h"
#include "word_export.h"

namespace dactyl::editor {

class EditorApp {
 public:
  // Loads the hand (model and meshes) from `data_dir`; false with `error`.
  bool Init(const std::string& data_dir, std::string* error);
  // Opens an alphabet folder; problems are listed, good letters editable.
  // Offers to restore a recovery left by a crash.
  // A folder without a readable manifest is refused (false, the reason in
  // the status line) while an alphabet is open, which stays as it was.
  bool Open(std::string dir);
  // Opens `dir` after asking to save unsaved changes.
  void RequestOpen(const std::string& dir);
  // Writes a new alphabet into the empty folder `dir` (a copy of the
  // current one, or blank) and opens it.
  Problems CreateAlphabet(const std::string& dir, bool copy);
  // Recently opened folders, newest first.
  const std::vector<std::string>& recent() const { return recent_; }
  // Writes the files the author changed; asks first when any of them
  // changed on disk since it was read.
  void Save();
  // Looks for files changed on disk by another program (the window
  // regained focus) and asks whether to reload them.
  void CheckDisk();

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
  // The release-table cell's transition: its two letters spelled with the
  // release skipped or played (EditorState::through_release).
  const Timeline& transition_timeline() const { return transition_timeline_; }
  // The stretch of it the viewport plays: from the first letter's hold to
  // the second's, EditorState::transition_time running from 0 to this.
  float transition_span() const { return transition_span_; }
  // The collision suggestion for every pair: the last finished check, of
  // the document's letters as they are unless collisions().checking() (it
  // runs on a thread of its own, a moment after the last edit of a letter).
  const ReleaseReview& review() const { return collisions_->review(); }
  const CollisionCheck& collisions() const { return *collisions_; }
  // Waits for the collision check of the document as it is (starting it if
  // it is due) and takes its result: a scripted run's last frame shows it.
  void FinishCollisionCheck();
  // The word preview: the same speller and release decisions as dactyl-play.
  app::PlayerState& word() { return word_; }
  // Reads a text file into the word preview; false with a message.
  bool LoadWordFile(const std::string& path, std::string* error);
  // Opens the export dialog for the word preview: glTF (`gif` false) or an
  // animated GIF seen from the viewport's camera.
  void RequestWordExport(bool gif);
  // Exports the word preview to `path` without asking (.gif renders over
  // the next frames); false, with the reason printed, when it cannot start.
  bool StartWordExport(const std::string& path);
  const GifExport& gif_export() const { return gif_; }
  // The tab to show first ("release", "word"), from the command line; the
  // panels take it once.
  std::string TakeInitialTab() { return std::move(initial_tab_); }
  void set_initial_tab(std::string tab) { initial_tab_ = std::move(tab); }

  // The viewport rectangle (pixels, top-left origin) the layout leaves.
  struct Rect { float x = 0, y = 0, w = 0, h = 0; };
  Rect viewport() const { return viewport_; }

 private:
  void Recheck();
  // The problems of the files and of the collision check.
  void RebuildProblems();
  void AdvancePlayback(float dt);
  // Centres the camera on the selected letter's hold (its palm and
  // fingers: the forearm runs out of the view), keeping its angle and
  // distance. Done whenever another letter is selected or the hand is
  // mirrored, and by View -> Frame the letter.
  void FrameLetter();
  // What the viewport plays now, and its caption ("Letter A, phase 2
  // (hold)", "Transition N -> A, release skipped, 0.47 s", "Word preview: ...").
  Workspace ShownWorkspace() const;
  std::string ViewportCaption() const;

  Document doc_;
  AlphabetFiles files_;  // What the files held as last loaded or saved.
  History history_;
  EditorState state_;
  Problems problems_;
  HandModel model_;
  std::vector<Mesh> meshes_;
  std::unique_ptr<gl::HandRenderer> renderer_;
  gl::Camera camera_;
  std::vector<Transform> nodes_;
  std::vector<Contact> contacts_;
  Timeline letter_timeline_;
  Timeline transition_timeline_;
  float transition_start_ = 0, transition_span_ = 0;
  app::PlayerState word_{doc_.alphabet()};
  Problems file_problems_;        // From loading and saving.
  float since_change_ = 0;
  float word_end_wait_ = 0;       // Pause at the end of a looped word.
  long word_changes_ = -1;
  struct TransitionKey {
    LetterId from = -1, to = -1;
    bool through = false;
    long changes = -1;
    bool operator==(const TransitionKey& o) const {
      return from == o.from && to == o.to && through == o.through && changes == o.changes;
    }
  } transition_key_;
  std::string initial_tab_;
  GifExport gif_;
  bool asking_export_ = false;
  bool export_gif_ = false;
  std::string export_error_;
  void DrawExportDialogs();
  // Starts a GIF (`gif_size` pixels square) or writes a glTF of the word
  // preview; prints the outcome for scripts and tests.
  Problems ExportWord(const std::string& path, bool gif, int gif_size, bool left);
  std::string status_;
  Rect viewport_;
  void DrawDialogs();
  void DrawDiskDialog();
  // Looks for files changed on disk and, when there are any, asks about
  // them (`at_save`: the save waits for the answer).
  void AskAboutDisk(bool at_save);
  // Files changed on disk, asked about in the "Changed on disk" dialog;
  // `disk_at_save_`: the dialog came from a save, which goes on after it.
  std::vector<AlphabetFiles::External> disk_changes_;
  bool asking_disk_ = false;
  bool disk_at_save_ = false;
  std::string disk_diff_;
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
  LetterId framed_letter_ = -1;    // What the camera was last centred on,
  bool framed_left_ = false;       // and for which hand.
  long timeline_changes_ = -1;
  std::vector<std::string> recent_;
  // Last: its thread reads model_, so it is joined before anything else
  // goes.
  std::unique_ptr<CollisionCheck> collisions_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_APP_EDITOR_APP_H_
