// SPDX-License-Identifier: MIT
// Reading the export's own buffer back in the glTF tests.
#ifndef DACTYL_TESTS_RUNTIME_EXPORT_GLTF_ACCESSOR_H_
#define DACTYL_TESTS_RUNTIME_EXPORT_GLTF_ACCESSOR_H_

#include <cstddef>
#include <cstring>
#include <vector>

#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_export.h"
#include "dactyl/model/skin.h"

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

// The rigid transform of quaternion (x, y, z, w) and translation t.
inline Transform FromTrs(const float* q, const float* t) {
  const float x = q[0], y = q[1], z = q[2], w = q[3];
  return {{1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)},
          {2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)},
          {2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)},
          {t[0], t[1], t[2]}};
}

// The skinned export's joints' model-space placements (joint j is node
// j + 1): their nodes' default TRS, or animation `animation`'s values at
// its sample `sample` (-1: none) where it has a channel.
inline std::vector<Transform> JointPlacements(const nlohmann::json& g, const GltfAsset& asset,
                                              const Skin& skin, int animation, int sample) {
  std::vector<Transform> world(skin.joint_count());
  for (int j = 0; j < skin.joint_count(); ++j) {
    const nlohmann::json& node = g["nodes"][j + 1];
    float q[4], t[3];
    for (int c = 0; c < 4; ++c) q[c] = node["rotation"][c];
    for (int c = 0; c < 3; ++c) t[c] = node["translation"][c];
    if (sample >= 0) {
      const nlohmann::json& anim = g["animations"][animation];
      for (const nlohmann::json& ch : anim["channels"]) {
        if (ch["target"]["node"] != j + 1) continue;
        const int out = anim["samplers"][ch["sampler"].get<int>()]["output"];
        if (ch["target"]["path"] == "rotation") {
          for (int c = 0; c < 4; ++c) q[c] = AccessorFloat(g, asset, out, sample, c, 4);
        } else {
          for (int c = 0; c < 3; ++c) t[c] = AccessorFloat(g, asset, out, sample, c, 3);
        }
      }
    }
    const Transform local = FromTrs(q, t);
    const int parent = skin.joints[j].parent;
    world[j] = parent < 0 ? local : world[parent] * local;
  }
  return world;
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_RUNTIME_EXPORT_GLTF_ACCESSOR_H_
