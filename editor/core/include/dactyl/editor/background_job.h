// SPDX-License-Identifier: MIT
// One piece of work on a thread of its own, its result handed to the UI
// thread once: what the Tune release button and the Look-alikes check run
// while the editor keeps drawing. One run at a time; the destructor waits
// for a run still going. (The collision check, which cancels and restarts
// on every edit, has its own worker: review_worker.h.)
#ifndef DACTYL_EDITOR_BACKGROUND_JOB_H_
#define DACTYL_EDITOR_BACKGROUND_JOB_H_

#include <atomic>
#include <functional>
#include <optional>
#include <thread>
#include <utility>

namespace dactyl::editor {

template <typename Result>
class BackgroundJob {
 public:
  BackgroundJob() = default;
  ~BackgroundJob() {
    if (thread_.joinable()) thread_.join();
  }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Runs `work` on the job's thread; false (nothing started) while a run
  // is going.
  bool Start(std::function<Result()> work) {
    if (running_) return false;
    if (thread_.joinable()) thread_.join();
    delivered_ = false;
    running_ = true;
    thread_ = std::thread([this, work = std::move(work)] {
      result_ = work();
      running_ = false;
    });
    return true;
  }
  bool busy() const { return running_; }
  // The finished run's result, once; nothing while it runs or after.
  std::optional<Result> Poll() {
    if (running_ || delivered_) return std::nullopt;
    delivered_ = true;
    thread_.join();
    return std::move(result_);
  }

 private:
  std::thread thread_;
  std::atomic<bool> running_{false};
  bool delivered_ = true;
  Result result_{};  // Written by the thread, read after running_ fell.
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_BACKGROUND_JOB_H_
