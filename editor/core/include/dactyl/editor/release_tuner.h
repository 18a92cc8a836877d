// SPDX-License-Identifier: MIT
// The editor's Tune release button: `dactyl release tune` for one letter
// (TuneRelease, release_tuning.h) on a thread of its own, so the editor
// keeps drawing for the second or so it takes. The tuned release comes
// back as one undoable command, only when it is better than the letter's
// own (fewer letters reached only through a collision, or shallower) and
// the letter has not changed meanwhile. One run at a time; the destructor
// waits for a run still going. No ImGui.
#ifndef DACTYL_EDITOR_RELEASE_TUNER_H_
#define DACTYL_EDITOR_RELEASE_TUNER_H_

#include <memory>
#include <optional>
#include <string>

#include "dactyl/collision/release_tuning.h"
#include "dactyl/editor/background_job.h"
#include "dactyl/editor/command.h"
#include "dactyl/editor/document.h"

namespace dactyl::editor {

class ReleaseTuner {
 public:
  // `model` must outlive the tuner.
  explicit ReleaseTuner(const HandModel& model) : model_(model) {}

  // Tunes the release of `letter` of `doc` as it is now; false (and
  // nothing started) while a run is going or when the letter is not a
  // loaded one.
  bool Start(const Document& doc, LetterId letter, int iterations = 3000);
  bool busy() const { return job_.busy(); }
  LetterId letter() const { return letter_; }

  struct Outcome {
    std::unique_ptr<Command> command;  // Null: nothing to change.
    std::string summary;               // For the status line.
  };
  // Once, after a run has finished: what to do with `doc` as it is now.
  std::optional<Outcome> Poll(const Document& doc);

 private:
  const HandModel& model_;
  LetterId letter_ = -1;
  Gesture before_;
  BackgroundJob<ReleaseTuning> job_;  // Last: joined first.
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_RELEASE_TUNER_H_
