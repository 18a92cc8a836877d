// SPDX-License-Identifier: MIT
// The files of the alphabet being edited, as the editor last read or wrote
// them: what each held (its content, and the stamp of its bytes), so that a
// save writes only the files the author changed since, and notices files
// that another program (or another editor) changed on disk meanwhile.
// Knows nothing of ImGui.
//
// What a save promises (docs/robustness.md): every file is written
// atomically, so each one on disk is either its old or its new version;
// letter files, the release table and the reference images' sidecar are
// written before the manifest, and
// when any of them fails the manifest is not written, so the manifest never
// lists a letter whose file is missing; the outcome names every file
// written and every file not written, with the reason.
#ifndef DACTYL_EDITOR_ALPHABET_FILES_H_
#define DACTYL_EDITOR_ALPHABET_FILES_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/editor/command.h"
#include "dactyl/editor/document.h"
#include "dactyl/io/alphabet_io.h"

namespace dactyl::editor {

class AlphabetFiles {
 public:
  AlphabetFiles() = default;
  // `doc` as just loaded from its folder; `stamps` from LoadAlphabet, with
  // that of references.json. `references_readable`: false when the sidecar
  // exists but could not be read, which then is never written over.
  AlphabetFiles(const Document& doc, FileStamps stamps, bool references_readable = true);

  // One file a save writes or removes.
  struct Change {
    std::string file;              // Inside the alphabet folder.
    std::string content;           // What is written; "" for a removal.
    bool remove = false;           // The old file of a renamed letter.
    bool changed_on_disk = false;  // It is no longer what was loaded.
  };
  // What saving `doc` would do: the files whose content differs from what
  // they held when loaded or last saved, and the old files of renamed
  // letters. Files the author did not change are never in it.
  std::vector<Change> Plan(const Document& doc) const;

  struct Outcome {
    std::vector<std::string> written;    // Files written (or removed).
    Problems problems;                   // Files not written, and why.
    std::vector<std::string> conflicts;  // Changed on disk: nothing written.
    bool saved() const { return conflicts.empty() && !problems.HasErrors(); }
  };
  // Writes Plan(doc). Unless `overwrite`, nothing is written when a file to
  // write changed on disk since it was read: the outcome lists them.
  Outcome Save(const Document& doc, bool overwrite);

  // A file that differs on disk from what the editor read or wrote.
  struct External {
    std::string file;
    bool edited_here = false;  // The author changed it too.
  };
  std::vector<External> ChangedOnDisk(const Document& doc) const;

  // The author chose to keep their version of `files`: the disk's present
  // state is taken as seen, so that a save writes the author's version
  // without asking again (and files the author did not change stay as the
  // disk has them).
  void KeepMine(const Document& doc, const std::vector<std::string>& files);

  // The commands that replace the author's version of `files` with the
  // disk's (`disk` and `disk_references`, loaded now with `stamps`), and
  // take the disk's version as what the files hold. One undo step when
  // executed together.
  std::vector<std::unique_ptr<Command>> Reload(const Document& doc,
                                               const std::vector<std::string>& files,
                                               const Alphabet& disk,
                                               const ReferenceImages& disk_references,
                                               const FileStamps& stamps);

  // The text the file holds here (the author's version) and on disk now,
  // for showing the difference.
  std::string OursText(const Document& doc, const std::string& file) const;
  std::string DiskText(const Document& doc, const std::string& file) const;

  // True when `letter` differs from its file as last loaded or saved.
  bool LetterEdited(const Letter& letter) const;

 private:
  // What `file` held when last read or written, formatted as the editor
  // writes it; nullopt when it was not one of the alphabet's files.
  std::optional<std::string> BaseContent(const std::string& file) const;
  // What `doc` would write into `file`; nullopt when it writes nothing there.
  std::optional<std::string> OurContent(const Document& doc, const std::string& file) const;
  bool ChangedOnDisk(const std::string& dir, const std::string& file) const;
  void Wrote(const Document& doc, const std::string& file, const std::string& content);

  Alphabet manifest_;                        // Settings and letter list, no gestures.
  std::map<std::string, Gesture> gestures_;  // By file name.
  ReleaseTable table_;                       // Empty when the file was missing.
  ReferenceImages references_;               // Those of the document's letters.
  bool references_readable_ = true;
  std::map<LetterId, std::string> files_by_id_;  // Each letter's file.
  FileStamps stamps_;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_ALPHABET_FILES_H_
