// SPDX-License-Identifier: MIT
// The pieces the two glTF exports share (gltf_export.cpp: the segments;
// gltf_skinned_export.cpp: one skinned mesh): the binary buffer and its
// accessors, quaternions, the sample times, the material and the
// animation's extras. Private to dactyl_core.
#ifndef DACTYL_EXPORT_GLTF_BUILDER_H_
#define DACTYL_EXPORT_GLTF_BUILDER_H_

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dactyl/model/transform.h"
#include "dactyl/motion/timeline.h"

namespace dactyl::gltf {

constexpr int kUnsignedByte = 5121;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

struct Quat {
  float x = 0, y = 0, z = 0, w = 1;
};

// The rotation of `t` as a unit quaternion (Shepperd's method).
Quat ToQuat(const Transform& t);

// The rotation mirrored by x -> -x (S R S with S = diag(-1, 1, 1)):
// (x, y, z, w) -> (x, -y, -z, w).
inline Quat MirrorQuat(Quat q) { return {q.x, -q.y, -q.z, q.w}; }

// parent^-1 * child for rigid transforms.
Transform Local(const Transform& parent, const Transform& child);

// The binary buffer and the accessors into it, one bufferView each.
class BufferBuilder {
 public:
  explicit BufferBuilder(nlohmann::json* gltf) : gltf_(gltf) {}

  // Appends `count` elements of `type` ("VEC3", ...) with `components`
  // values of T each; returns the accessor index. `target` 0: none.
  template <typename T>
  int Add(const T* data, size_t count, int components, const char* type, int component_type,
          int target, const std::vector<float>* min = nullptr,
          const std::vector<float>* max = nullptr) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    const size_t offset = bin_.size();
    const size_t bytes = count * components * sizeof(T);
    bin_.resize(offset + bytes);
    if (bytes > 0) std::memcpy(bin_.data() + offset, data, bytes);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target != 0) view["target"] = target;
    (*gltf_)["bufferViews"].push_back(view);
    nlohmann::json accessor = {{"bufferView", (*gltf_)["bufferViews"].size() - 1},
                               {"componentType", component_type},
                               {"count", count},
                               {"type", type}};
    if (min != nullptr) accessor["min"] = *min;
    if (max != nullptr) accessor["max"] = *max;
    (*gltf_)["accessors"].push_back(accessor);
    return static_cast<int>((*gltf_)["accessors"].size()) - 1;
  }

  std::vector<uint8_t> Take() {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    return std::move(bin_);
  }

 private:
  nlohmann::json* gltf_;
  std::vector<uint8_t> bin_;
};

// Per-component minimum and maximum of `count` vectors of `n` floats.
void Bounds(const float* data, size_t count, int n, std::vector<float>* lo, std::vector<float>* hi);

// The sample times: every 1/fps and the timeline's end.
std::vector<float> SampleTimes(float duration, float fps);

// Appends q to `rotations` (x, y, z, w a sample), as -q when that is nearer
// the last sample (q and -q are the same rotation; the nearer one makes the
// interpolation take the short way).
void AppendRotation(Quat q, std::vector<float>* rotations);

// True when some sample of `values` (`components` floats each) differs
// from the first.
bool Varies(const std::vector<float>& values, int components);

// The asset's header, scene index, empty buffer views and accessors, and
// the one material "skin" (its base colour white when `vertex_colors`: the
// vertices' COLOR_0 then is the albedo, which glTF multiplies by it).
nlohmann::json NewAsset(bool vertex_colors = false);

// The animation's extras: the text, its letters with their times, the hand.
nlohmann::json SpellingExtras(const Timeline& timeline, const std::string& text, bool left);

// The asset as glTF's JSON text. The spelled text in its extras is any
// bytes the user gave: where they are not UTF-8 it is written with U+FFFD
// rather than thrown on (the speller skipped those bytes).
std::string Serialize(const nlohmann::json& gltf);

}  // namespace dactyl::gltf

#endif  // DACTYL_EXPORT_GLTF_BUILDER_H_
