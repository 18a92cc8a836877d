// SPDX-License-Identifier: MIT
// The dactyl command-line tool's subcommands. They are written in terms of
// the shared layer (app/: options, loading, framing, rendering, caps), whose
// names they use unqualified.
#ifndef DACTYL_APPS_DACTYL_COMMAND_H_
#define DACTYL_APPS_DACTYL_COMMAND_H_

#include "dactyl/app/options.h"

namespace dactyl::cli {

using namespace dactyl::app;

int RunCheck(int argc, char** argv);
int RunSpell(int argc, char** argv);
int RunRender(int argc, char** argv);
int RunRelease(int argc, char** argv);
int RunExport(int argc, char** argv);
int RunPose(int argc, char** argv);

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_COMMAND_H_
