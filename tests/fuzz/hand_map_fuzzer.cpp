// SPDX-License-Identifier: MIT
// libFuzzer target: the rigged hand's mapping file; a map it accepts has a
// positive scale and only named joints.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dactyl/io/gltf_skin_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dactyl::Result<dactyl::HandMap> r = dactyl::ParseHandMap(text, "hand.map.json");
  if (r.value) {
    if (!(r.value->scale > 0)) __builtin_trap();
    for (const auto& entry : r.value->joints) {
      if (entry.first.empty()) __builtin_trap();
    }
  }
  return 0;
}
