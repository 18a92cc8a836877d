// SPDX-License-Identifier: MIT
#include "frame_beacon.h"

#include <cstdio>
#include <cstdlib>

namespace dactyl::app {
namespace {

struct Beacon {
  std::FILE* file = nullptr;
  long frame = 0;
  Beacon() {
    const char* path = std::getenv("DACTYL_FRAME_FILE");
    if (path != nullptr && *path != '\0') file = std::fopen(path, "w");
  }
  ~Beacon() {
    if (file != nullptr) std::fclose(file);
  }
};

}  // namespace

void ReportFrame(size_t waiting) {
  static Beacon beacon;
  ++beacon.frame;
  if (beacon.file == nullptr) return;
  // One line of a fixed width, written over the last in one write: a
  // reader never sees half of one frame's line and half of another's.
  std::rewind(beacon.file);
  std::fprintf(beacon.file, "%12ld %8zu\n", beacon.frame, waiting);
  std::fflush(beacon.file);
}

}  // namespace dactyl::app
