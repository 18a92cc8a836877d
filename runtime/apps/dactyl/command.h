// SPDX-License-Identifier: MIT
// The dactyl command-line tool's subcommands and their shared parsing.
#ifndef DACTYL_APPS_DACTYL_COMMAND_H_
#define DACTYL_APPS_DACTYL_COMMAND_H_

#include "args.h"

namespace dactyl::cli {

int RunCheck(int argc, char** argv);
int RunSpell(int argc, char** argv);
int RunRender(int argc, char** argv);
int RunRelease(int argc, char** argv);
int RunExport(int argc, char** argv);

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_COMMAND_H_
