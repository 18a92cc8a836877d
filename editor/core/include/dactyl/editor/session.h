// SPDX-License-Identifier: MIT
// Session: one alphabet folder open in the editor, and what goes with it
// apart from any window: the document and its undo history, what its files
// held when read (AlphabetFiles), the files changed on disk by another
// program, the crash recovery and the recently opened folders. Every edit
// goes through Execute(), Undo() or Redo(). The dialogs that ask the author
// stay in the app; the session says what there is to ask about and does
// what the author chose. Knows nothing of ImGui.
#ifndef DACTYL_EDITOR_SESSION_H_
#define DACTYL_EDITOR_SESSION_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/editor/alphabet_files.h"
#include "dactyl/editor/command.h"
#include "dactyl/editor/document.h"
#include "dactyl/editor/history.h"
#include "dactyl/editor/recovery.h"

namespace dactyl::editor {

class Session {
 public:
  // Recoveries are kept under `recovery_root` (one folder per alphabet);
  // $DACTYL_RECOVERY_DIR, when set at Open(), takes its place.
  explicit Session(std::string recovery_root = Recovery::DefaultRoot());

  // Opens the alphabet folder `dir`: problems are kept in file_problems(),
  // good letters are editable, and the history starts empty. A folder that
  // is missing or holds no readable manifest is refused while an alphabet
  // is open (false, the reason in `why`), which then stays as it was; with
  // none open an empty document takes the folder. A loaded folder goes to
  // the front of the recent list; a recovery of it becomes recovered().
  bool Open(std::string dir, std::string* why);
  // Writes a new alphabet into the empty folder `dir`: a copy of the open
  // one ("Copy of <name>"), or a blank one with its timing. Does not open it.
  Problems CreateAlphabet(const std::string& dir, bool copy) const;

  // The one door for edits. `on_change` (set_on_change) runs after every
  // edit, undo and redo.
  void Execute(std::unique_ptr<Command> command);
  // `touched`: what the step changed (History::Undo).
  bool Undo(Command::Touched* touched = nullptr);
  bool Redo(Command::Touched* touched = nullptr);
  void set_on_change(std::function<void()> on_change) { on_change_ = std::move(on_change); }
  // Counts every edit, undo and redo since the session began.
  long changes() const { return changes_; }

  const Document& doc() const { return doc_; }
  History& history() { return history_; }
  const History& history() const { return history_; }
  bool dirty() const { return history_.IsDirty(); }
  // True when the letter differs from its file as last read or written.
  bool LetterDirty(LetterId id) const;
  // The problems of reading the files (whole-alphabet checks left out: they
  // are made again on the document as it is) and of saving them.
  const Problems& file_problems() const { return file_problems_; }

  // Recently opened folders, newest first, at most 8, each once; kept in
  // UserConfigDir()/recent.txt.
  const std::vector<std::string>& recent() const { return recent_; }

  // What a save did.
  struct SaveResult {
    enum class Kind {
      kSaved,     // Everything the author changed is written (maybe nothing).
      kConflict,  // Nothing written: a file to write changed on disk.
      kFailed,    // Some files not written: `problems` says which and why.
    };
    Kind kind = Kind::kSaved;
    std::string status;  // One line for the status bar.
    Problems problems;
  };
  // Writes the files the author changed, and nothing when any of them
  // changed on disk since it was read (then ask with FindDiskChanges(true)
  // and save again with the author's answer). A clean save removes the
  // recovery.
  SaveResult Save();

  // Looks for files changed on disk by another program; true when there
  // are any (disk_changes()). `at_save`: a save waits for the answer
  // (disk_at_save()).
  bool FindDiskChanges(bool at_save);
  const std::vector<AlphabetFiles::External>& disk_changes() const { return disk_changes_; }
  bool disk_at_save() const { return disk_at_save_; }
  // The question is answered (or dropped): no save waits for it any more.
  void EndDiskQuestion() { disk_at_save_ = false; }
  // The author's answers about `files`: the disk's version as one undoable
  // edit (false when the folder no longer loads), or the author's own.
  bool ReloadFromDisk(const std::vector<std::string>& files);
  void KeepMine(const std::vector<std::string>& files);
  // "=== file (- yours, + on disk)" and a line diff, for each of `files`.
  std::string DiskDiff(const std::vector<std::string>& files) const;

  // Every $DACTYL_AUTOSAVE_SECONDS (default 20) of `dt`, writes the
  // document to the recovery when it has unsaved edits not written yet.
  void Autosave(float dt);
  // The unsaved state a crashed session left for this folder, if any.
  const std::optional<Alphabet>& recovered() const { return recovered_; }
  // Brings recovered() back as ordinary, undoable edits (a step a letter,
  // one for the release table) and forgets it.
  void RestoreRecovery();
  // Removes the recovery file (a clean close or a discarded change), and
  // with DiscardRecovery also the offer.
  void RemoveRecovery() const { recovery_.Remove(doc_.dir()); }
  void DiscardRecovery() {
    RemoveRecovery();
    recovered_.reset();
    recovered_references_.reset();
  }

 private:
  void LoadRecent();
  void SaveRecent() const;
  void Changed();

  Document doc_;
  AlphabetFiles files_;  // What the files held as last loaded or saved.
  History history_;
  Problems file_problems_;
  std::vector<AlphabetFiles::External> disk_changes_;
  bool disk_at_save_ = false;
  Recovery recovery_;
  std::optional<Alphabet> recovered_;
  std::optional<ReferenceImages> recovered_references_;  // Its reference images.
  float since_autosave_ = 0;
  long changes_ = 0;
  long autosaved_at_ = -1;  // changes_ at the last autosave.
  std::vector<std::string> recent_;
  std::function<void()> on_change_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_SESSION_H_
