// SPDX-License-Identifier: MIT
// How a long computation tells its caller how far it has come, and how the
// caller stops it early. The collision checks of a whole alphabet sweep
// every ordered pair of letters: a thousand letters take seconds to
// minutes, which an editor must spend on another thread (and be able to
// abandon when the alphabet changes) and a command line should show.
#ifndef DACTYL_PROGRESS_H_
#define DACTYL_PROGRESS_H_

#include <cstdint>
#include <functional>

namespace dactyl {

// Called on the computing thread between pieces of work with how many of
// `total` units are done (0 <= done <= total; each call's done at least the
// last's; done == total in the last call of a computation that ran to the
// end). Returning false stops the computation at that call: what it then
// returns is incomplete, for the caller to throw away. An empty hook (the
// default everywhere) is never called and changes nothing.
using ProgressHook = std::function<bool(int64_t done, int64_t total)>;

// Calls `hook` if it is set: false when it asks to stop.
inline bool ReportProgress(const ProgressHook& hook, int64_t done, int64_t total) {
  return !hook || hook(done, total);
}

}  // namespace dactyl

#endif  // DACTYL_PROGRESS_H_
