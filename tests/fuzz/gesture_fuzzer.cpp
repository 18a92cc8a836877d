// SPDX-License-Identifier: MIT
// libFuzzer target: the gesture XML loader. Any input must give a gesture
// or problems, never a crash, a hang or unbounded memory.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dactyl/io/gesture_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dactyl::Result<dactyl::Gesture> r = dactyl::ParseGesture(text, "fuzz.xml");
  if (r.value && !r.value->IsValid()) __builtin_trap();  // Loaded means usable.
  // Even with errors (values read as their limits), every value lies inside
  // its DOF's limits.
  if (r.value) {
    for (const dactyl::Phase& phase : r.value->phases) {
      for (int d = 0; d < dactyl::kDofCount; ++d) {
        const dactyl::DofInfo& info = dactyl::GetDofInfo(d);
        if (!(phase[d] >= info.min && phase[d] <= info.max)) __builtin_trap();
      }
    }
  }
  return 0;
}
