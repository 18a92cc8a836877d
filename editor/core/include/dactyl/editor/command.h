// SPDX-License-Identifier: MIT
// Commands: the only way the document changes. Each stores the values it
// needs to redo and undo itself (never pointers into the document) and
// addresses letters by id.
#ifndef DACTYL_EDITOR_COMMAND_H_
#define DACTYL_EDITOR_COMMAND_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/editor/document.h"

namespace dactyl::editor {

class Command {
 public:
  virtual ~Command() = default;
  // Applies the change (also for redo).
  virtual void Do(Document& doc) = 0;
  virtual void Undo(Document& doc) = 0;
  // "Set index_1x", "Delete phase 2 of B", ...
  virtual std::string Label() const = 0;
  // What an undo or redo of it shows the author: the letter it changed
  // and, when it changed one phase, that phase (-1: none, or keep the
  // selected one). `undone`: as it is after Undo(), else after Do().
  struct Touched {
    LetterId letter = -1;
    int phase = -1;
  };
  virtual Touched TouchedBy(bool undone) const {
    (void)undone;
    return {};
  }
  // Folds `next` (executed right after this one) into this command, as one
  // slider drag becomes one undo step. False when they do not combine.
  virtual bool MergeWith(const Command& next) {
    (void)next;
    return false;
  }
};

// Sets one DOF of one phase. Consecutive sets of the same value merge.
std::unique_ptr<Command> SetDof(LetterId letter, int phase, int dof, float before, float after);

// Sets every DOF of one phase (a drag in the viewport); consecutive sets
// of the same phase merge until the step is sealed.
std::unique_ptr<Command> SetPhase(LetterId letter, int phase, const Phase& before,
                                  const Phase& after, std::string label);

// Replaces a letter's whole gesture: every structural phase edit (add,
// insert, duplicate, delete, move, paste, reset) is one of these.
std::unique_ptr<Command> ReplaceGesture(LetterId letter, Gesture before, Gesture after,
                                        std::string label);

// Adds a letter at `index` (a new id is chosen on first Do and kept).
std::unique_ptr<Command> AddLetter(int index, Letter letter);
// Deletes a letter, remembering it and its place.
std::unique_ptr<Command> DeleteLetter(const Document& doc, LetterId letter);
// Renames a letter and its file; the release table's pairs of the letter
// go with it, in the same step.
std::unique_ptr<Command> RenameLetter(const Document& doc, LetterId letter, std::string name,
                                      std::string file);
// Sets the alphabet's name, language, handedness, timing and release-table
// file to those of `after` (its letters are ignored).
std::unique_ptr<Command> ReplaceSettings(const Document& doc, const Alphabet& after,
                                         std::string label);
// True when `a` and `b` have the same settings (what ReplaceSettings sets).
bool SameSettings(const Alphabet& a, const Alphabet& b);
// Sets the letter's reference image (nullopt: none) from `before` to
// `after`. Consecutive sets of the same letter with the same label (one
// slider's drag) merge until the step is sealed.
std::unique_ptr<Command> SetReference(LetterId letter, std::optional<ReferenceImage> before,
                                      std::optional<ReferenceImage> after, std::string label);
// Several commands as one undo step, done in order and undone in reverse.
std::unique_ptr<Command> Composite(std::vector<std::unique_ptr<Command>> commands,
                                   std::string label);

// Replaces the whole release table (applying the collision suggestion).
std::unique_ptr<Command> ReplaceReleaseTable(ReleaseTable before, ReleaseTable after,
                                             std::string label);
// Sets a release-table pair's entry: direct, partial or the release.
std::unique_ptr<Command> SetReleaseEntry(std::string from, std::string to,
                                         ReleaseTable::Entry before, ReleaseTable::Entry after);
// The same between skipped (true) and released (false).
std::unique_ptr<Command> SetReleaseSkip(std::string from, std::string to, bool before, bool after);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_COMMAND_H_
