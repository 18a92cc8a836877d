// SPDX-License-Identifier: MIT
// The editor's collision check on a thread of its own. The whole check of
// an alphabet (ReleaseReview::Update, CheckPhaseCollisions and the
// transitions stuck even through the release) sweeps every ordered pair of
// letters: 15 ms for 26 letters, 12 s for 1,000, far too long for a frame.
//
// Start() takes a copy of the alphabet and checks it on a std::thread; the
// UI thread calls Poll() every frame and gets the finished result once.
// The next Start() (or Cancel(), or the destructor) stops a run still going
// at the sweep's next progress call, joins its thread and throws its
// result away: only the latest run's result is ever delivered. While a run
// goes on, the UI reads nothing of it but progress(). No ImGui.
#ifndef DACTYL_EDITOR_REVIEW_WORKER_H_
#define DACTYL_EDITOR_REVIEW_WORKER_H_

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include "dactyl/alphabet.h"
#include "dactyl/editor/release_review.h"
#include "dactyl/hand_model.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

// A finished check of one alphabet.
struct ReviewResult {
  long generation = 0;  // As given to Start().
  ReleaseReview review;
  // CheckPhaseCollisions, then ReleaseReview::StuckTransitions.
  Problems problems;
};

class ReviewWorker {
 public:
  // `model` must outlive the worker.
  explicit ReviewWorker(const HandModel& model);
  // Stops a run still going and joins its thread.
  ~ReviewWorker();
  ReviewWorker(const ReviewWorker&) = delete;
  ReviewWorker& operator=(const ReviewWorker&) = delete;

  // Checks `alphabet` (the worker's own copy), its problems named with
  // paths in `dir`; the result carries `generation`. A run still going is
  // stopped and its thread joined first (it stops within a few dozen
  // paths of the sweep), a result not yet polled is dropped.
  void Start(Alphabet alphabet, std::string dir, long generation);
  // Stops a run still going and joins its thread; nothing is delivered.
  // Returns the work the run had done when it was told to stop.
  struct Work {
    int64_t done = 0;   // Units: one a path swept, one a letter checked.
    int64_t total = 0;  // 0 until the run has counted its paths.
  };
  Work Cancel();
  // Waits until the latest run has finished (for scripted runs, which
  // must show its result); Poll() then delivers it.
  void Wait();

  // The latest run's result, once, when it has finished; otherwise
  // nothing. UI thread.
  std::optional<ReviewResult> Poll();
  // True from Start() until Poll() has delivered or Cancel() dropped the
  // run. UI thread.
  bool busy() const { return busy_; }
  // How far the latest run is, 0 to 1 (1 once it has finished). Any thread.
  float progress() const;
  // The latest run's work so far (where it stopped, after Cancel()).
  Work work() const;

 private:
  // The thread's body: checks `alphabet` and posts the result.
  void Run(const Alphabet& alphabet, const std::string& dir, long generation);
  // Cancel(), for Start() and the destructor too.
  Work Stop();

  const HandModel* model_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  // The latest run's work: total first, then done, so that done <= total
  // for any reader that loads done first.
  std::atomic<int64_t> done_{0};
  std::atomic<int64_t> total_{0};
  // Set (release) by the thread once result_ is written; the UI reads
  // result_ only after seeing it (acquire) and joining.
  std::atomic<bool> finished_{false};
  std::optional<ReviewResult> result_;
  bool busy_ = false;
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_REVIEW_WORKER_H_
