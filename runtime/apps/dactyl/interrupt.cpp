// SPDX-License-Identifier: MIT
#include "interrupt.h"

#include <signal.h>

#include <csignal>
#include <cstdio>

namespace dactyl::cli {
namespace {

volatile sig_atomic_t g_signal = 0;

void Record(int signal) { g_signal = signal; }

}  // namespace

void CatchInterrupts() {
#ifdef _WIN32
  // Windows has no sigaction: its C runtime calls the handler for Ctrl+C
  // (SIGINT) once and then restores the default, as SA_RESETHAND does.
  for (int signal : {SIGINT, SIGTERM}) {
    if (std::signal(signal, Record) == SIG_IGN) std::signal(signal, SIG_IGN);
  }
#else
  for (int signal : {SIGINT, SIGTERM}) {
    struct sigaction old;
    if (sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action = {};
    action.sa_handler = Record;
    sigemptyset(&action.sa_mask);
    // Interrupted writes go on; the next signal ends the program.
    action.sa_flags = SA_RESTART | SA_RESETHAND;
    sigaction(signal, &action, nullptr);
  }
#endif
}

int Interrupted() { return g_signal; }

int ReportInterrupted(const std::string& what) {
  const int signal = g_signal;
  std::fprintf(stderr, "dactyl: interrupted (%s): %s\n",
               signal == SIGINT    ? "SIGINT"
               : signal == SIGTERM ? "SIGTERM"
                                   : "signal",
               what.c_str());
  return 128 + signal;
}

}  // namespace dactyl::cli
