// SPDX-License-Identifier: MIT
// Reading the export's own buffer back in the glTF tests.
#ifndef DACTYL_TESTS_RUNTIME_EXPORT_GLTF_ACCESSOR_H_
#define DACTYL_TESTS_RUNTIME_EXPORT_GLTF_ACCESSOR_H_

#include <cstddef>
#include <cstring>
#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_export.h"

namespace dactyl::testing {

// The float at accessor `a` of glTF `g`, element `i`, component `c` of `n`
// (a float accessor in `asset`'s buffer, tightly packed).
inline float AccessorFloat(const nlohmann::json& g, const GltfAsset& asset, int a, size_t i, int c,
                           int n) {
  const nlohmann::json& acc = g["accessors"][a];
  const nlohmann::json& view = g["bufferViews"][acc["bufferView"].get<int>()];
  float v;
  std::memcpy(&v, asset.bin.data() + view["byteOffset"].get<size_t>() + (i * n + c) * 4, 4);
  return v;
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_RUNTIME_EXPORT_GLTF_ACCESSOR_H_
