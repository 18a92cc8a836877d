// SPDX-License-Identifier: MIT
#include "dactyl/editor/review_worker.h"

#include <algorithm>
#include <exception>
#include <utility>

#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/io/platform.h"

namespace dactyl::editor {
namespace {

// The check gives way to the UI thread and the GL driver's threads (Mesa's
// llvmpipe rasterizes on as many threads as there are cores); the
// platform's call says how (dactyl/io/platform.h).
void GiveWayToTheUi() { LowerThreadPriority(); }

}  // namespace

ReviewWorker::ReviewWorker(const HandModel& model) : model_(&model), thread_([this] { Loop(); }) {}

ReviewWorker::~ReviewWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    ++latest_;  // Stops a run still going.
  }
  wake_.notify_one();
  thread_.join();
}

void ReviewWorker::Start(Alphabet alphabet, std::string dir, long generation) {
  std::optional<ReviewResult> unpolled;  // Freed after the lock.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++latest_;
    job_ = Job{std::move(alphabet), std::move(dir), generation, latest_};
    work_id_ = latest_;
    work_ = Work{};
    finished_ = false;
    unpolled = std::move(result_);
    result_.reset();
  }
  wake_.notify_one();
  busy_ = true;
}

ReviewWorker::Work ReviewWorker::Cancel() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++latest_;
  job_.reset();
  finished_ = false;
  const Work asked = work_;
  idle_.wait(lock, [this] { return !running_; });
  result_.reset();
  busy_ = false;
  return asked;
}

void ReviewWorker::Wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !running_ && !job_; });
}

std::optional<ReviewResult> ReviewWorker::Poll() {
  std::optional<ReviewResult> result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!result_) return std::nullopt;
    result = std::move(result_);
    result_.reset();
  }
  busy_ = false;
  return result;
}

float ReviewWorker::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return 1;
  return work_.total > 0 ? std::min(1.f, static_cast<float>(work_.done) / work_.total) : 0.f;
}

ReviewWorker::Work ReviewWorker::work() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return work_;
}

bool ReviewWorker::Report(uint64_t id, int64_t done, int64_t total) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (id == work_id_) work_ = Work{done, total};  // Also where a stopped run stopped.
  return id == latest_;
}

void ReviewWorker::Loop() {
  GiveWayToTheUi();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || job_; });
    if (quit_) return;
    std::optional<Job> job = std::move(job_);
    job_.reset();
    running_ = true;
    lock.unlock();
    std::optional<ReviewResult> result = Run(*job);
    lock.lock();
    if (result && job->id == latest_) {
      result_ = std::move(result);
      finished_ = true;
    }
    running_ = false;
    idle_.notify_all();
    // A dropped result and the job's alphabet are freed outside the lock
    // (a thousand letters' review takes a while).
    lock.unlock();
    result.reset();
    job.reset();
    lock.lock();
  }
}

std::optional<ReviewResult> ReviewWorker::Run(const Job& job) {
  // The units: every path of the sweep, then every letter of the phase
  // check (a letter's few paths take about as long as one pair's).
  const Alphabet& alphabet = job.alphabet;
  const int64_t letters = static_cast<int64_t>(alphabet.letters.size());
  int64_t paths = 0;
  ReviewResult result{job.generation, ReleaseReview(*model_), {}};
  try {
    const bool swept = result.review.Update(alphabet, [&](int64_t done, int64_t total) {
      paths = total;
      return Report(job.id, done, total + letters);
    });
    if (!swept) return std::nullopt;
    result.problems = CheckPhaseCollisions(
        alphabet, *model_, job.dir, kDefaultCollisionTolerance,
        [&](int64_t done, int64_t) { return Report(job.id, paths + done, paths + letters); });
    if (!Report(job.id, paths + letters, paths + letters)) return std::nullopt;
    result.problems.Append(result.review.StuckTransitions(alphabet, job.dir));
  } catch (const std::exception& e) {
    // Most likely out of memory (tens of thousands of letters): said in
    // the problems, never the editor's end with unsaved work.
    result = ReviewResult{job.generation, ReleaseReview(*model_), {}};
    result.problems.AddError(job.dir, 0, std::string("the collision check stopped: ") + e.what());
  }
  return result;
}

}  // namespace dactyl::editor
