// SPDX-License-Identifier: MIT
// The last guard of dactyl's and dactyl-play's main: an exception that
// escapes a command (std::bad_alloc when an input asks for more memory than
// there is) ends the program with one line on stderr and status 1, never
// with "terminate called after throwing ..." and an abort. The stack is
// unwound first, so an unfinished output (a GIF's temporary file) is
// removed by its owner's destructor.
#ifndef DACTYL_APP_MAIN_GUARD_H_
#define DACTYL_APP_MAIN_GUARD_H_

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "dactyl/app/options.h"
#include "dactyl/io/platform.h"

namespace dactyl::app {

// Returns run(argc, argv), argv in UTF-8 (dactyl::ProgramArguments), or
// kExitProblems after printing
// "PROGRAM: out of memory: ..." or "PROGRAM: internal error: WHAT" when it
// throws.
template <typename Run>
int RunGuarded(const char* program, Run run, int argc, char** argv) {
  try {
    std::vector<std::string> args = ProgramArguments(argc, argv);
    std::vector<char*> pointers;
    for (std::string& arg : args) pointers.push_back(arg.data());
    pointers.push_back(nullptr);
    return run(static_cast<int>(args.size()), pointers.data());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory: the input needs more than the memory available\n",
                 program);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: an unknown exception\n", program);
  }
  return kExitProblems;
}

}  // namespace dactyl::app

#endif  // DACTYL_APP_MAIN_GUARD_H_
