// SPDX-License-Identifier: MIT
// libFuzzer target: the OBJ mesh loader; a mesh it accepts must have only
// indices of its own vertices.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dactyl/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dactyl::Result<dactyl::Mesh> r = dactyl::ParseObjMesh(text, "segment.obj");
  if (r.value) {
    if (r.value->normals.size() != r.value->positions.size()) __builtin_trap();
    for (uint32_t i : r.value->indices) {
      if (i >= r.value->positions.size()) __builtin_trap();
    }
  }
  return 0;
}
