// SPDX-License-Identifier: MIT
#include "dactyl/editor/history.h"

namespace dactyl::editor {

void History::Execute(Document& doc, std::unique_ptr<Command> command) {
  command->Do(doc);
  if (cursor_ < static_cast<int>(steps_.size())) {
    steps_.resize(cursor_);  // The redo branch is gone.
    if (saved_cursor_ > cursor_) saved_cursor_ = -1;
  }
  if (!sealed_ && cursor_ > 0 && cursor_ != saved_cursor_ &&
      steps_[cursor_ - 1]->MergeWith(*command)) {
    return;
  }
  steps_.push_back(std::move(command));
  ++cursor_;
  sealed_ = false;
}

bool History::Undo(Document& doc, Command::Touched* touched) {
  if (!CanUndo()) return false;
  steps_[--cursor_]->Undo(doc);
  if (touched != nullptr) *touched = steps_[cursor_]->TouchedBy(true);
  sealed_ = true;
  return true;
}

bool History::Redo(Document& doc, Command::Touched* touched) {
  if (!CanRedo()) return false;
  steps_[cursor_++]->Do(doc);
  if (touched != nullptr) *touched = steps_[cursor_ - 1]->TouchedBy(false);
  sealed_ = true;
  return true;
}

std::string History::UndoLabel() const { return CanUndo() ? steps_[cursor_ - 1]->Label() : ""; }

std::string History::RedoLabel() const { return CanRedo() ? steps_[cursor_]->Label() : ""; }

void History::MarkSaved() {
  saved_cursor_ = cursor_;
  sealed_ = true;  // A merge would change the saved step.
}

bool History::IsDirty() const { return cursor_ != saved_cursor_; }

}  // namespace dactyl::editor
