// SPDX-License-Identifier: MIT
#include "progress_line.h"

#include <cstdio>
#include <utility>

#include "dactyl/io/platform.h"

namespace dactyl::cli {
namespace {

constexpr double kQuietSeconds = 1;  // Work shorter than this prints nothing.
constexpr int kBarWidth = 30;

}  // namespace

ProgressLine::ProgressLine(std::string what)
    : what_(std::move(what)),
      start_(std::chrono::steady_clock::now()),
      terminal_(StderrIsTerminal()) {}

bool ProgressLine::Update(int64_t done, int64_t total) {
  if (total <= 0) return true;
  if (!shown_ && std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() <
                     kQuietSeconds) {
    return true;
  }
  const bool end = done >= total;
  const long long d = done, t = total;
  if (terminal_) {
    const int percent = static_cast<int>(done * 100 / total);
    if (percent == last_ && !end) return true;
    const int filled = static_cast<int>(done * kBarWidth / total);
    const std::string bar = std::string(filled, '=') + std::string(kBarWidth - filled, ' ');
    std::fprintf(stderr, "\r%s [%s] %3d %% (%lld/%lld)", what_.c_str(), bar.c_str(), percent, d, t);
    if (end) std::fputc('\n', stderr);
    last_ = percent;
  } else {
    const int tenth = static_cast<int>(done * 10 / total);
    if (tenth == last_) return true;
    std::fprintf(stderr, "%s %lld/%lld\n", what_.c_str(), d, t);
    last_ = tenth;
  }
  shown_ = true;
  return true;
}

ProgressHook ProgressLine::Hook() {
  return [this](int64_t done, int64_t total) { return Update(done, total); };
}

}  // namespace dactyl::cli
