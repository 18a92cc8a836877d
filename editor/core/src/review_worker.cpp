// SPDX-License-Identifier: MIT
#include "dactyl/editor/review_worker.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <exception>
#include <utility>

#include "dactyl/alphabet_collisions.h"

namespace dactyl::editor {
namespace {

// The check gives way to the UI thread and the GL driver's threads (Mesa's
// llvmpipe rasterizes on as many threads as there are cores): on Linux each
// thread has a nice value of its own. 10, not 19: against a busy core's
// other work (a build) the check still gets about a tenth of it, not 1.5 %.
// Elsewhere it runs at the UI's priority.
void GiveWayToTheUi() {
#if defined(__linux__)
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
}

}  // namespace

ReviewWorker::ReviewWorker(const HandModel& model) : model_(&model) {}

ReviewWorker::~ReviewWorker() { Stop(); }

void ReviewWorker::Start(Alphabet alphabet, std::string dir, long generation) {
  Stop();
  done_ = 0;
  total_ = 0;
  busy_ = true;
  thread_ = std::thread([this, alphabet = std::move(alphabet), dir = std::move(dir),
                         generation] { Run(alphabet, dir, generation); });
}

ReviewWorker::Work ReviewWorker::Cancel() { return Stop(); }

ReviewWorker::Work ReviewWorker::Stop() {
  stop_ = true;
  const Work asked = work();
  if (thread_.joinable()) thread_.join();
  stop_ = false;
  finished_ = false;
  result_.reset();
  busy_ = false;
  return asked;
}

void ReviewWorker::Wait() {
  if (thread_.joinable()) thread_.join();
}

std::optional<ReviewResult> ReviewWorker::Poll() {
  if (!finished_.load(std::memory_order_acquire)) return std::nullopt;
  if (thread_.joinable()) thread_.join();  // It has posted its result: no wait.
  finished_ = false;
  busy_ = false;
  std::optional<ReviewResult> result = std::move(result_);
  result_.reset();
  return result;
}

float ReviewWorker::progress() const {
  if (finished_) return 1;
  const Work w = work();
  return w.total > 0 ? std::min(1.f, static_cast<float>(w.done) / w.total) : 0.f;
}

ReviewWorker::Work ReviewWorker::work() const {
  Work w;
  w.done = done_;  // Before total_: see the members.
  w.total = total_;
  return w;
}

void ReviewWorker::Run(const Alphabet& alphabet, const std::string& dir, long generation) {
  GiveWayToTheUi();
  // The units: every path of the sweep, then every letter of the phase
  // check (a letter's few paths take about as long as one pair's).
  const int64_t letters = static_cast<int64_t>(alphabet.letters.size());
  int64_t paths = 0;
  ReviewResult result{generation, ReleaseReview(*model_), {}};
  try {
    const bool swept = result.review.Update(alphabet, [&](int64_t done, int64_t total) {
      paths = total;
      total_ = total + letters;
      done_ = done;
      return !stop_;
    });
    if (!swept) return;
    result.problems =
        CheckPhaseCollisions(alphabet, *model_, dir, kDefaultCollisionTolerance,
                             [&](int64_t done, int64_t) {
                               done_ = paths + done;
                               return !stop_;
                             });
    if (stop_) return;
    result.problems.Append(result.review.StuckTransitions(alphabet, dir));
  } catch (const std::exception& e) {
    // Most likely out of memory (tens of thousands of letters): said in
    // the problems, never the editor's end with unsaved work.
    result = ReviewResult{generation, ReleaseReview(*model_), {}};
    result.problems.AddError(dir, 0, std::string("the collision check stopped: ") + e.what());
  }
  result_ = std::move(result);
  done_ = total_.load();
  finished_.store(true, std::memory_order_release);
}

}  // namespace dactyl::editor
