// SPDX-License-Identifier: MIT
// History: the undo stack, and the one door through which the document
// changes. A command executed right after another may merge into it (a
// slider drag) until the step is sealed (the widget is released).
#ifndef DACTYL_EDITOR_HISTORY_H_
#define DACTYL_EDITOR_HISTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "dactyl/editor/command.h"

namespace dactyl::editor {

class History {
 public:
  // Does `command` and records it (dropping anything that could be redone).
  void Execute(Document& doc, std::unique_ptr<Command> command);
  // Ends the current step: the next command will not merge into it.
  void Seal() { sealed_ = true; }
  // Undoes or redoes a step; `touched`, when given, receives what it
  // changed (Command::TouchedBy), for the editor to select.
  bool Undo(Document& doc, Command::Touched* touched = nullptr);
  bool Redo(Document& doc, Command::Touched* touched = nullptr);
  bool CanUndo() const { return cursor_ > 0; }
  bool CanRedo() const { return cursor_ < static_cast<int>(steps_.size()); }
  // Labels of the step Undo / Redo would take, or "".
  std::string UndoLabel() const;
  std::string RedoLabel() const;

  // Remembers the current state as saved; IsDirty() is true whenever the
  // document's state differs from it in history.
  void MarkSaved();
  bool IsDirty() const;
  int size() const { return static_cast<int>(steps_.size()); }

 private:
  std::vector<std::unique_ptr<Command>> steps_;
  int cursor_ = 0;        // Steps [0, cursor_) are done.
  int saved_cursor_ = 0;  // -1 when the saved state can no longer be reached.
  bool sealed_ = true;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_HISTORY_H_
