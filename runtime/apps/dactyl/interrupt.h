// SPDX-License-Identifier: MIT
// Ctrl+C (SIGINT) and SIGTERM during a long render. The handler only
// records the signal; the render loops ask between frames and return, so
// that an unfinished output is cleaned up (GifWriter's destructor removes
// its temporary file; every PNG already written is whole) and the program
// exits with 128 + the signal: 130 or 143.
#ifndef DACTYL_APPS_DACTYL_INTERRUPT_H_
#define DACTYL_APPS_DACTYL_INTERRUPT_H_

#include <string>

namespace dactyl::cli {

// From now on SIGINT and SIGTERM are recorded instead of ending the
// program, except a signal the parent set to be ignored (it stays ignored).
// A second signal ends the program at once, as by default.
void CatchInterrupts();

// The signal recorded since CatchInterrupts, or 0.
int Interrupted();

// Prints "dactyl: interrupted (SIGTERM): WHAT" and returns the status to
// exit with, 128 + the signal.
int ReportInterrupted(const std::string& what);

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_INTERRUPT_H_
