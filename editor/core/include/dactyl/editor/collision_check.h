// SPDX-License-Identifier: MIT
// The editor's collision check of its document, as the panels see it: the
// review and the problems of the last finished check, kept until a newer
// one has finished for the letters as they are. The check itself runs on
// ReviewWorker's thread; this decides when it must run again (after an
// edit of a letter, not of the release table alone, which the check does
// not read) and whether a finished one may be shown (not when a letter
// was edited after it started: the check of the edit follows). The app
// starts a due check a moment after the last edit, so that a slider drag,
// an edit a frame, does not restart it every frame. No ImGui.
#ifndef DACTYL_EDITOR_COLLISION_CHECK_H_
#define DACTYL_EDITOR_COLLISION_CHECK_H_

#include <string>

#include "dactyl/editor/release_review.h"
#include "dactyl/editor/review_worker.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

// True when the collision check of `a` says what the check of `b` says:
// the same letters (names, files, whether they loaded, gestures) in the
// same order. The release table and the timing play no part in it.
bool SameCollisionInput(const Alphabet& a, const Alphabet& b);

class CollisionCheck {
 public:
  // `model` must outlive the check.
  explicit CollisionCheck(const HandModel& model);

  // A new document: the old one's run is stopped and waited for, its review
  // and problems dropped, and `alphabet` checked at once; its problems
  // name files in `dir`.
  void Open(const Alphabet& alphabet, const std::string& dir);
  // After every edit of the document, `alphabet` as it now is: a new
  // check is due when its letters differ from those last started.
  void Edited(const Alphabet& alphabet);
  // Starts the check of `alphabet` (the document as it is) on the worker,
  // stopping a run still going.
  void Start(const Alphabet& alphabet);
  // Every frame: takes a finished run's review and problems unless a
  // check is due (a letter was edited after the run started). True when
  // it took them.
  bool Poll();
  // Starts the check if it is due, waits for it and takes it: a scripted
  // run's last frame shows the document's own check.
  void Finish(const Alphabet& alphabet);

  // A letter was edited since the last Start().
  bool due() const { return due_; }
  // A run is going on, or has finished and waits for Poll().
  bool running() const { return worker_.busy(); }
  // The review and problems are not (yet) the letters' as they are.
  bool checking() const { return due_ || running(); }
  // How far the run is, 0 to 1 (0 while a check is due).
  float progress() const { return due_ ? 0.f : worker_.progress(); }

  // The last finished check's, for the letters it was started on.
  const ReleaseReview& review() const { return review_; }
  // CheckPhaseCollisions, then the transitions stuck even through the
  // release; empty until the document's first check has finished.
  const Problems& problems() const { return problems_; }

 private:
  const HandModel* model_;
  std::string dir_;
  ReleaseReview review_;
  Problems problems_;
  Alphabet started_;  // The alphabet of the last Start().
  bool due_ = false;
  long runs_ = 0;
  ReviewWorker worker_;  // Last: its thread is joined before the rest goes.
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_COLLISION_CHECK_H_
