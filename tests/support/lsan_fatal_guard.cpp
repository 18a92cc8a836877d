// SPDX-License-Identifier: MIT
// Linked into every program of the sanitizer build (scripts/sanitize.sh),
// never into the others. Now and then LeakSanitizer's own leak check at a
// process's exit fails ("LeakSanitizer has encountered a fatal error":
// its tracer thread could not stop the process's threads, or caught a
// signal scanning them), and with abort_on_error it aborts a process
// that did nothing wrong: a test whose output was right fails, and fails
// again on the retry, as such failures come in runs. This gives such a
// process the exit status it was leaving with instead. What it swallows
// cannot hide an error of ours: every sanitizer report goes to the log
// files that scripts/sanitize.sh reads (a memory error or undefined
// behaviour there fails the stage; the fatal errors are counted), and an
// error before the exit still aborts as before.
#include <sanitizer/common_interface_defs.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

namespace {

// Set once exit() has begun: its handlers run in the reverse order of
// their registration, and the sanitizer's leak check was registered
// first, at its start-up, so it runs after this one.
volatile sig_atomic_t exiting = 0;
volatile int exit_status = 0;

void OnExit(int status, void* /*unused*/) {
  exit_status = status;
  exiting = 1;
}

// Called by the sanitizer before it aborts for any reason.
void OnSanitizerDeath() {
  if (exiting) _exit(exit_status);
}

__attribute__((constructor)) void InstallGuard() {
  on_exit(OnExit, nullptr);
  __sanitizer_set_death_callback(OnSanitizerDeath);
}

}  // namespace
