// SPDX-License-Identifier: MIT
// How far a long command has come, on stderr: on a terminal one line
// redrawn with \r,
//   sweeping paths [=============                 ]  43 % (86144/200100)
// otherwise (a log, a pipe) a line each tenth of the way,
//   sweeping paths 86144/200100
// Nothing for work that is over within about a second: quick runs print
// what they always printed.
#ifndef DACTYL_APPS_DACTYL_PROGRESS_LINE_H_
#define DACTYL_APPS_DACTYL_PROGRESS_LINE_H_

#include <chrono>
#include <cstdint>
#include <string>

#include "dactyl/progress.h"

namespace dactyl::cli {

class ProgressLine {
 public:
  // `what` leads the line ("rendering frame", "sweeping paths"); the
  // second the line may first show is counted from here.
  explicit ProgressLine(std::string what);

  // `done` of `total` units are done. Always true: as a ProgressHook it
  // never stops the work.
  bool Update(int64_t done, int64_t total);
  // Update() as a hook for the runtime's long computations; the line must
  // outlive the computation.
  ProgressHook Hook();

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  bool terminal_;
  bool shown_ = false;  // Anything printed yet.
  int last_ = -1;       // The percent (terminal) or tenth (otherwise) last shown.
};

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_PROGRESS_LINE_H_
