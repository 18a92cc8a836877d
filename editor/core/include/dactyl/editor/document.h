// SPDX-License-Identifier: MIT
// The editor's document: one alphabet folder being edited. Knows nothing of
// ImGui. Letters carry stable ids, so that commands keep addressing the
// right letter when others are added, deleted or renamed. Beside the
// alphabet it holds each letter's reference image (the sidecar
// references.json), by id: a renamed letter keeps its image, and a deleted
// one gets it back with undo.
#ifndef DACTYL_EDITOR_DOCUMENT_H_
#define DACTYL_EDITOR_DOCUMENT_H_

#include <map>
#include <string>
#include <vector>

#include "dactyl/io/reference_images_io.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

using LetterId = int;

class Document {
 public:
  Document() = default;
  // Wraps a loaded alphabet; `dir` is where it is saved. References of
  // letters the alphabet lacks are left out.
  Document(Alphabet alphabet, std::string dir, const ReferenceImages& references = {});

  const Alphabet& alphabet() const { return alphabet_; }
  const std::string& dir() const { return dir_; }

  // Index of the letter with `id` in alphabet().letters, or -1.
  int IndexOf(LetterId id) const;
  LetterId IdAt(int index) const { return ids_[index]; }
  int letter_count() const { return static_cast<int>(ids_.size()); }
  Letter* FindLetter(LetterId id);
  const Letter* FindLetter(LetterId id) const;

  // Edits, for commands only (see history.h). Each returns false when the
  // target does not exist (the document is left unchanged).
  bool SetGesture(LetterId id, const Gesture& gesture);
  // `value` is clamped to the DOF's limits.
  bool SetPhaseValue(LetterId id, int phase, int dof, float value);
  // Inserts `letter` at `index` (clamped) under `id`; a new id when -1.
  LetterId InsertLetter(int index, Letter letter, LetterId id = -1);
  bool RemoveLetter(LetterId id);
  bool RenameLetter(LetterId id, const std::string& name, const std::string& file);
  void SetReleaseEntry(const std::string& from, const std::string& to,
                       const ReleaseTable::Entry& entry);
  void SetReleaseTable(const ReleaseTable& table) { alphabet_.release_table = table; }
  // Takes the name, language, handedness, timing and release-table file of
  // `settings` (its letters are ignored).
  void SetSettings(const Alphabet& settings);
  // Sets (or, with nullptr, removes) the letter's reference image, its
  // numbers clamped to their ranges.
  void SetReference(LetterId id, const ReferenceImage* reference);

  // The letter's reference image, or nullptr.
  const ReferenceImage* Reference(LetterId id) const;
  // The references of the document's letters, by name, in the letters'
  // order: what references.json holds.
  ReferenceImages References() const;

  bool operator==(const Document& o) const;
  bool operator!=(const Document& o) const { return !(*this == o); }

 private:
  Alphabet alphabet_;
  std::string dir_;
  std::vector<LetterId> ids_;  // Parallel to alphabet_.letters.
  // Kept for deleted letters too (an undo brings them back with it).
  std::map<LetterId, ReferenceImage> references_;
  LetterId next_id_ = 1;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_DOCUMENT_H_
