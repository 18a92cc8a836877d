// SPDX-License-Identifier: MIT
// The editor's collision check on a thread of its own. The whole check of
// an alphabet (ReleaseReview::Update, CheckPhaseCollisions and the
// transitions stuck even through the release) sweeps every ordered pair of
// letters: 15 ms for 26 letters, 8–13 s for 1,000, far too long for a frame.
//
// The worker's one std::thread waits for a job. Start() hands it a copy of
// the alphabet and returns at once; the UI thread calls Poll() every frame
// and gets the finished result once. The next Start() (or Cancel(), or the
// destructor) tells a run still going to stop, which it does at the
// sweep's next progress call, and its result is thrown away: only the
// latest run's result is ever delivered. Start() never waits for the old
// run (laying out and freeing a thousand letters' paths takes tenths of a
// second); Cancel() and the destructor do. The UI reads nothing of a run
// but its progress, under a mutex that the run takes for a moment every 16
// paths. No ImGui.
#ifndef DACTYL_EDITOR_REVIEW_WORKER_H_
#define DACTYL_EDITOR_REVIEW_WORKER_H_

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "dactyl/editor/release_review.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/motion/alphabet.h"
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
  // `model` must outlive the worker. Starts the worker's thread.
  explicit ReviewWorker(const HandModel& model);
  // Stops a run still going and joins the thread.
  ~ReviewWorker();
  ReviewWorker(const ReviewWorker&) = delete;
  ReviewWorker& operator=(const ReviewWorker&) = delete;

  // Checks `alphabet` (the worker's own copy), its problems named with
  // paths in `dir`; the result carries `generation`. A run still going is
  // told to stop and a result not yet polled is dropped; returns at once.
  void Start(Alphabet alphabet, std::string dir, long generation);
  // Stops a run still going and waits until the thread has let go of it;
  // nothing is delivered. Returns the run's work when it was told to stop.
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
  // How far the latest run is, 0 to 1 (1 once it has finished).
  float progress() const;
  // The latest run's work so far; after Cancel(), where it stopped (within
  // 16 paths of where it was told to).
  Work work() const;

 private:
  struct Job {
    Alphabet alphabet;
    std::string dir;
    long generation = 0;
    uint64_t id = 0;
  };
  // The thread's body: one job after another until told to quit.
  void Loop();
  // Checks one job; nothing when it was told to stop.
  std::optional<ReviewResult> Run(const Job& job);
  // The run `id` has done `done` of `total`: false when it is to stop.
  bool Report(uint64_t id, int64_t done, int64_t total);

  const HandModel* model_;
  bool busy_ = false;  // UI thread only.

  // All below under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable wake_;  // The thread: a job, or quit.
  std::condition_variable idle_;  // Cancel(), Wait(): the thread is between jobs.
  uint64_t latest_ = 0;           // The latest Start()'s or Cancel()'s id.
  std::optional<Job> job_;        // Waiting for the thread.
  bool running_ = false;          // The thread is on a job.
  bool quit_ = false;
  uint64_t work_id_ = 0;  // The run work_ is of: the latest Start()'s.
  Work work_;
  bool finished_ = false;  // That run has finished (its result posted).
  std::optional<ReviewResult> result_;

  std::thread thread_;  // Last: started once the rest exists.
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_REVIEW_WORKER_H_
