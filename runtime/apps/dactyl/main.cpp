// SPDX-License-Identifier: MIT
// dactyl: the command-line tool. `dactyl --help` lists the commands.
#include <cstdio>
#include <string>

#include "command.h"
#include "dactyl/app/main_guard.h"

namespace {

constexpr const char* kUsage = R"(Usage: dactyl COMMAND [OPTIONS]

Dactyl turns text into a 3D hand that fingerspells it.

Commands:
  check DIR             validate an alphabet: list every problem; the exit
                        status is 1 when there are errors
  spell DIR TEXT...     print the timeline of TEXT spelled with the alphabet:
                        each letter's start, duration, hold and release
  render DIR TEXT...    images without a display: --out a frame, --frames a
                        PNG sequence, --gif an animation, --contact-sheet
                        every letter's hold phase in a labelled grid
  release suggest DIR   sweep every letter pair for fingers passing through
                        each other; suggest (--write) the release table
  release tune DIR L... tune release phases until every letter can follow
  export DIR TEXT...    the spelled text as glTF 2.0 (--out FILE.glb or .gltf)
                        or as BVH motion capture (--out FILE.bvh)
  pose fit FILE [DIR]   fit a pose to a photo's hand landmarks (MediaPipe
                        Hands); --letter L --phase N write it into DIR

DIR is an alphabet folder (holding alphabet.json) or the name of a bundled
alphabet, such as "international".

Run "dactyl COMMAND --help" for a command's options.
)";

int Run(int argc, char** argv) {
  using namespace dactyl::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "-h" || command == "--help" || command == "help") {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (command == "--version") {
    std::puts("dactyl 0.1.0");
    return kExitOk;
  }
  if (command == "check") return RunCheck(argc, argv);
  if (command == "spell") return RunSpell(argc, argv);
  if (command == "render") return RunRender(argc, argv);
  if (command == "release") return RunRelease(argc, argv);
  if (command == "export") return RunExport(argc, argv);
  if (command == "pose") return RunPose(argc, argv);
  std::fprintf(stderr, "dactyl: unknown command '%s' (see dactyl --help)\n", command.c_str());
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) { return dactyl::app::RunGuarded("dactyl", Run, argc, argv); }
