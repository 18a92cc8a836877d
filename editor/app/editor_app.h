// SPDX-License-Identifier: MIT
// EditorApp: the editor's window contents. Holds the session (document,
// history, files, recovery; editor/core) and the preview playback, the view
// state and the hand; panels (editor/panels/) draw from it and ask it for
// changes through Execute(). Its members are defined by idea, one file
// each: editor_app.cpp (the frame, the session's glue, the word export),
// menus.cpp, dialogs.cpp, browse.cpp, shortcuts.cpp, reference_images.cpp and
// ../panels/viewport_panel.cpp.
#ifndef DACTYL_EDITOR_APP_EDITOR_APP_H_
#define DACTYL_EDITOR_APP_EDITOR_APP_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/app/camera_mouse.h"
#include "dactyl/app/file_chooser.h"
#include "dactyl/app/options.h"
#include "dactyl/app/player_state.h"
#include "dactyl/app/reference_image_cache.h"
#include "dactyl/app/reference_layout.h"
#include "dactyl/editor/collision_check.h"
#include "dactyl/editor/editor_state.h"
#include "dactyl/editor/last_folders.h"
#include "dactyl/editor/lookalike_check.h"
#include "dactyl/editor/preview.h"
#include "dactyl/editor/release_review.h"
#include "dactyl/editor/release_tuner.h"
#include "dactyl/editor/session.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/timeline.h"
#include "word_export.h"

namespace dactyl::editor {

// What the panels' text fields hold from one frame to the next (view
// state, not the document's).
struct PanelText {
  std::string letter_name;      // The add, rename and duplicate letter popups.
  std::string word_file;        // The word preview's text file field,
  std::string word_file_error;  // and why that file did not load.
  // The reference image's path field: what it holds, for which letter,
  // the document's image it last showed, and why a typed path was refused.
  std::string reference_path;
  LetterId reference_letter = -1;
  std::string reference_shown;
  std::string reference_error;
};

// The kinds of file dialogs, each opening in the folder it last used
// (LastFolders).
inline constexpr char kAlphabetFolders[] = "alphabet";    // Open, New alphabet.
inline constexpr char kExportFolders[] = "export";        // The word's glTF and GIF.
inline constexpr char kTextFolders[] = "text";            // The word preview's text file.
inline constexpr char kLandmarksFolders[] = "landmarks";  // Import pose.
inline constexpr char kReferenceFolders[] = "reference";  // A letter's reference image.
inline constexpr char kHandFolders[] = "hand";            // A rigged hand and its mapping.

class EditorApp {
 public:
  EditorApp();

  // Loads the hand (model, segments and the skin `hand` names) from
  // `data_dir` and sets up its renderer; false (the problems printed) when
  // the editor cannot show it.
  bool Init(const std::string& data_dir, const app::HandMeshChoice& hand);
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
  // Writes the files the author changed; asks first when any of them
  // changed on disk since it was read.
  void Save();
  // Looks for files changed on disk by another program (the window
  // regained focus) and asks whether to reload them.
  void CheckDisk();

  // One frame: the panels (ImGui) and the hand in the space between them.
  void Frame(int width, int height, float dt);
  // Draws the hand into the viewport rectangle; call after ImGui::Render
  // (viewport_panel.cpp).
  void DrawViewport(int framebuffer_width, int framebuffer_height);
  // The pointer (window pixels) and its buttons this frame, before the
  // ImGui frame: in the viewport, over the still phase of a letter, a left
  // drag on a part of the hand poses it (inverse kinematics moves that
  // finger's or the thumb's DOFs so that the part's end follows the
  // pointer in the plane facing the camera; on the palm, the wrist): one
  // undo step a drag. Elsewhere the camera's mouse of every program
  // (app::CameraMouse: a left drag turns the hand, a right or middle drag
  // pans, the wheel zooms), unless ImGui has the mouse (viewport_panel.cpp).
  void ViewportMouse(const app::MouseFrame& mouse);
  // The viewport shows the selected phase standing still (not the letter
  // playing, a word or a transition): what ghosts and posing drags need.
  bool PhaseShownStill() const;
  // A key pressed (or repeated) with `mods`, GLFW's codes: Ctrl+S saves,
  // Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo outside text fields,
  // Ctrl+L switches hands. True for Ctrl+Q: the window is to close (it
  // asks first; shortcuts.cpp).
  bool Shortcut(int key, int mods);

  // The window is asked to close: with unsaved changes the app asks to
  // save, discard or cancel first. True when it may close now.
  bool RequestClose();
  // True once the user chose Save or Discard in the closing dialog.
  bool close_allowed() const { return close_allowed_; }

  void Execute(std::unique_ptr<Command> command) { session_.Execute(std::move(command)); }
  // Each selects what the step changed (EditorState::SelectTouched).
  void Undo() {
    Command::Touched touched;
    if (session_.Undo(&touched)) state_.SelectTouched(doc(), touched);
  }
  void Redo() {
    Command::Touched touched;
    if (session_.Redo(&touched)) state_.SelectTouched(doc(), touched);
  }

  const Document& doc() const { return session_.doc(); }
  History& history() { return session_.history(); }
  EditorState& state() { return state_; }
  const Problems& problems() const { return problems_; }
  gl::Camera& camera() { return camera_; }
  PanelText& panel_text() { return panel_text_; }
  // True when the letter differs from the file on disk.
  bool LetterDirty(LetterId id) const { return session_.LetterDirty(id); }
  bool dirty() const { return session_.dirty(); }
  std::string Title() const;
  // What the viewport plays (editor/core preview.h).
  const Timeline& letter_timeline() const { return preview_.letter_timeline(); }
  const Timeline& transition_timeline() const { return preview_.transition_timeline(); }
  float transition_span() const { return preview_.transition_span(); }
  // The collision suggestion for every pair: the last finished check, of
  // the document's letters as they are unless collisions().checking() (it
  // runs on a thread of its own, a moment after the last edit of a letter).
  const ReleaseReview& review() const { return collisions_->review(); }
  const CollisionCheck& collisions() const { return *collisions_; }
  // Gesture -> Tune release: the selected letter's release tuned behind
  // the editor; applied as one undo step when it is done (AdvancePlayback).
  void TuneSelectedRelease();
  const ReleaseTuner& tuner() const { return *tuner_; }
  // The Look-alikes tab: the check behind the editor, its last result, and
  // a pair shown (its first letter selected, the second as a ghost, from
  // the viewer's view).
  void CheckLookalikes();
  bool lookalikes_busy() const { return lookalike_check_->busy(); }
  const std::optional<LookalikeResult>& lookalikes() const { return lookalikes_; }
  void CompareLookalike(const LookalikeResult::Pair& pair);
  // Waits for the collision check of the document as it is (starting it if
  // it is due) and takes its result: a scripted run's last frame shows it.
  void FinishCollisionCheck();
  // The word preview: the same speller and release decisions as dactyl-play.
  app::PlayerState& word() { return preview_.word(); }
  // Reads a text file into the word preview; an error (path: why) when it
  // cannot.
  Problems LoadWordFile(const std::string& path);
  // What the word preview exports to: glTF, or frames seen from the
  // viewport's camera as an animated GIF or a video.
  enum class WordExportKind { kGltf, kGif, kVideo };
  // Opens the export dialog for the word preview.
  void RequestWordExport(WordExportKind kind);
  // Exports the word preview to `path` without asking (.gif, .mp4 and
  // .webm render over the next frames); false, with the reason printed,
  // when it cannot start.
  bool StartWordExport(const std::string& path);
  const FrameExport& frame_export() const { return frame_export_; }

  // A "Browse..." button (ImGui id `id`) beside the path field `field`
  // (browse.cpp): the desktop's file chooser as `request` says, starting in
  // the field's folder, else where dialogs of `folders` (kAlphabetFolders
  // ...) were last used, else request.folder. The chosen path goes into
  // the field (a later frame; then `then` runs) for the author to confirm;
  // a cancelled chooser leaves it as it was. True when the chooser opened.
  // Without a display for it the button is disabled and says so.
  bool BrowseButton(const char* id, app::ChooserRequest request, const char* folders,
                    std::string* field, std::function<void()> then = {});
  // True once, on the frame after a chooser for `field` closed: the field
  // is to take the keyboard (ImGui::SetKeyboardFocusHere before it).
  bool TakeFocus(const std::string* field);
  // `path` was confirmed in a dialog of `folders`: the next chooser of that
  // kind opens in its folder.
  void RememberFolder(const char* folders, const std::string& path) {
    last_folders_.Remember(folders, path);
  }
  // The folder dialogs of `folders` last used; empty when none did.
  std::string LastFolder(const char* folders) { return last_folders_.Get(folders); }
  // The tab to show first ("release", "word"), from the command line; the
  // panels take it once.
  std::string TakeInitialTab() { return std::move(initial_tab_); }
  void set_initial_tab(std::string tab) { initial_tab_ = std::move(tab); }

  // The viewport rectangle (pixels, top-left origin) the layout leaves.
  using Rect = app::PixelRect;
  Rect viewport() const { return viewport_; }

  // The selected letter's reference image (reference_images.cpp): the
  // file at `typed` (absolute, or relative to the alphabet folder or else
  // to the current folder), kept relative to the alphabet folder, as one
  // undoable step. False, with the reason in the panel's field and the
  // status line, when it is no PNG or JPEG that can be shown.
  bool LoadReferenceImage(const std::string& typed);
  // Sets or removes (nullopt) the selected letter's reference; slider
  // drags of one `label` merge until the history is sealed.
  void SetReference(std::optional<ReferenceImage> after, const std::string& label);

 private:
  // After every edit, undo and redo (Session's on_change).
  void Recheck();
  // The problems of the files and of the collision check.
  void RebuildProblems();
  void AdvancePlayback(float dt);
  // Centres the camera on the selected letter's hold (its palm and
  // fingers: the forearm runs out of the view), keeping its angle and
  // distance. Done whenever another letter is selected or the hand is
  // mirrored, and by View -> Frame the letter.
  void FrameLetter();
  // The File, Edit and View menus and the status line (menus.cpp).
  void DrawMenuBar();
  // What the viewport plays, in its top-left corner (viewport_panel.cpp).
  void DrawViewportCaption();
  // The reference image of the letter the viewport shows, or nullptr; and
  // where it and the hand go (reference_images.cpp).
  // The viewport's views, inside the hand's part of it: the first, which
  // the mouse turns and poses, and, with a second view or a letter
  // compared side by side, the second in the right half.
  struct Views {
    Rect main;
    std::optional<Rect> second;
  };
  Views ViewRects() const;
  // The camera the viewport draws (and picks) with: the camera, farther
  // off when the view is split.
  gl::Camera ViewCamera() const;
  // The letter compared with the selected one (its hold), when it is one
  // still there and the selected letter is shown still.
  const Letter* ComparedLetter() const;
  const ReferenceImage* ShownReference() const;
  app::ReferenceLayout ShownReferenceLayout() const;
  // Draws the shown letter's reference image into the framebuffer, over
  // the background and under the hand (reference_images.cpp).
  void DrawReferenceImage(const ReferenceImage& reference, int framebuffer_height);
  // The reference images' problems for RebuildProblems; true when the
  // images referenced changed since last asked (Recheck).
  Problems ReferenceProblems() const;
  bool ReferencedImagesChanged();
  // Every modal dialog (dialogs.cpp).
  void DrawDialogs();
  // File -> Browse: the chosen folder, to open with Enter or Open.
  void DrawOpenDialog();
  void DrawNewAlphabetDialog();
  void DrawSaveDialogs();
  void DrawRestoreDialog();
  void DrawDiskDialog();
  void DrawExportDialogs();
  // File -> Import pose: a landmarks file's fitted pose into the selected
  // phase.
  void DrawImportPoseDialog();
  // Edit -> Alphabet settings (settings_dialog.cpp).
  void DrawSettingsDialog();
  // View -> Compare with -> Another alphabet (compare_dialog.cpp): reads
  // the alphabet in `folder` (or a bundled one by name) to compare with;
  // false and `error` when it cannot be read.
  void DrawCompareAlphabetDialog();
  bool LoadCompareAlphabet(const std::string& folder, std::string* error);
  // View -> Hand mesh -> A rigged hand (hand_dialog.cpp): wears the glTF
  // hand `hand` (empty: the bundled one) with its mapping file `hand_map`
  // (empty: none) instead of the skin drawn and exported now; false and
  // `error` (the file, the line, what is wrong) when it cannot.
  void DrawHandDialog();
  bool WearHand(const std::string& hand, const std::string& hand_map, std::string* error);
  // Looks for files changed on disk and, when there are any, asks about
  // them (`at_save`: the save waits for the answer).
  void AskAboutDisk(bool at_save);
  // A chooser of alphabet folders titled `title`, starting beside the open
  // alphabet (browse.cpp).
  app::ChooserRequest AlphabetChooser(const char* title) const;
  // Hands a closed file chooser's answer to its field (browse.cpp; every
  // frame).
  void PollBrowse();
  // Starts a GIF or a video of the word preview (by the name's extension:
  // `size` pixels square, `fps`, the letter strip when `strip`) or writes
  // a glTF of it; prints the outcome for scripts and tests.
  Problems ExportWord(const std::string& path, WordExportKind kind, int size, int fps, bool strip,
                      bool left);

  Session session_;
  Preview preview_{session_.doc().alphabet()};
  EditorState state_;
  Problems problems_;
  HandModel model_;
  std::vector<Mesh> meshes_;
  std::optional<Skin> skin_;  // What Export glTF writes (as dactyl export); none: the segments.
  std::string hand_name_;     // The rigged hand's file name; empty: the bundled hand.
  std::unique_ptr<gl::HandRenderer> renderer_;
  gl::Camera camera_;
  std::vector<Transform> nodes_;
  std::vector<Contact> contacts_;
  float since_change_ = 0;
  std::string initial_tab_;
  FrameExport frame_export_;
  std::string status_;
  Rect viewport_;
  app::ReferenceImageCache reference_images_;
  int reference_generation_ = 0;   // Of reference_images_ when last listed.
  std::string referenced_images_;  // Letters and images, when last listed.
  app::CameraMouse camera_mouse_;
  // The viewport's posing drag (viewport_panel.cpp).
  struct PoseDrag {
    bool active = false;
    int node = -1;        // The part dragged.
    Vec3 local;           // Its end, in its frame.
    Vec3 anchor, facing;  // The plane it moves in (model space).
  } drag_;
  int hover_node_ = -1;  // The part under the pointer that a drag would pose.
  bool left_before_ = false;
  // View -> Second view: the same pose from a preset view, beside the
  // first; View -> Compare with: another letter's hold over the hand (a
  // ghost) or beside it.
  std::optional<gl::View> second_view_;
  LetterId compare_letter_ = -1;
  // Compare with another alphabet: its letter of the selected one's name.
  std::optional<Alphabet> other_alphabet_;
  std::string data_dir_;  // Where the bundled alphabets are.
  bool compare_beside_ = false;
  LetterId framed_letter_ = -1;  // What the camera was last centred on,
  bool framed_left_ = false;     // and for which hand.
  PanelText panel_text_;

  // The dialogs to open next frame, and what their fields hold (kept from
  // one opening to the next).
  // ImGui::BeginPopupModal as every dialog of the editor opens.
  bool BeginDialog(const char* title);
  // True while a modal dialog waits for an answer: one stayed open after
  // the last frame, or one is about to open.
  bool DialogOpen() const {
    return dialog_shown_ || asking_new_ || asking_open_ || asking_to_close_ || asking_to_open_ ||
           asking_to_restore_ || asking_disk_ || asking_export_ || asking_import_ ||
           asking_settings_ || asking_compare_ || asking_hand_;
  }
  bool dialog_shown_ = false;
  bool asking_new_ = false;
  bool asking_open_ = false;  // The Open dialog, with a folder chosen.
  bool asking_to_close_ = false;
  bool asking_to_open_ = false;
  bool asking_to_restore_ = false;
  bool asking_disk_ = false;  // About Session::disk_changes().
  bool asking_export_ = false;
  bool asking_import_ = false;
  bool asking_settings_ = false;
  bool asking_compare_ = false;
  bool asking_hand_ = false;
  bool close_allowed_ = false;
  std::string pending_open_;  // A folder to open once the user answers.
  std::string open_path_;     // File -> Open's folder field (and the Open dialog's).
  std::string disk_diff_;     // Shown in the "Changed on disk" dialog.
  struct NewAlphabetFields {
    std::string folder;
    int copy = 1;  // 1: a copy of the open alphabet, 0: blank.
    std::string error;
  } new_alphabet_;
  struct ExportFields {
    WordExportKind kind = WordExportKind::kGltf;
    std::string path;
    bool left = false;
    int size = 1;        // 240, 360, 480 pixels.
    int fps = 0;         // 25, 30, 60 frames a second.
    bool strip = false;  // The letter strip across the top of the frames.
    std::string error;
  } export_;
  struct ImportFields {
    std::string path;  // Kept: the next import starts in the same folder.
    std::string error;
  } import_;
  struct CompareFields {
    std::string folder;
    std::string error;
  } compare_;
  struct HandFields {
    std::string hand, hand_map;
    std::string error;
  } hand_;
  struct SettingsFields {
    Alphabet draft;  // The settings being edited (no letters).
  } settings_;

  // The desktop's file chooser, the field waiting for its answer and the
  // one to take the keyboard next (browse.cpp).
  app::FileChooser chooser_;
  LastFolders last_folders_;
  struct Browsing {
    std::string* field = nullptr;
    std::string folders;
    std::function<void()> then;
  } browsing_;
  const std::string* focus_field_ = nullptr;

  // Last: their threads read model_, so they are joined before anything
  // else goes.
  std::unique_ptr<ReleaseTuner> tuner_;
  app::HandMeshes lookalike_meshes_;
  std::optional<LookalikeResult> lookalikes_;
  // Which document (counted up by Open) each background job was started
  // for: a result of another is dropped.
  long document_ = 0, lookalike_document_ = 0, tuner_document_ = 0;
  std::unique_ptr<LookalikeCheck> lookalike_check_;
  std::unique_ptr<CollisionCheck> collisions_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_APP_EDITOR_APP_H_
