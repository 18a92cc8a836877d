// SPDX-License-Identifier: MIT
#include "dactyl/editor/pose_presets.h"

#include <array>

#include "dactyl/model/dof.h"

namespace dactyl::editor {
namespace {

constexpr int kFirstHandshapeDof = static_cast<int>(Dof::kThumb1x);

// The thumb's and fingers' values of each preset, from thumb_1x to
// pinky_2x (docs/dofs.md): thumb CMC flexion, rotation, abduction, MCP
// flexion; then per finger MCP abduction, MCP flexion, PIP flexion.
using Handshape = std::array<float, kDofCount - kFirstHandshapeDof>;
Handshape HandshapeOf(PosePreset preset) {
  switch (preset) {
    case PosePreset::kFlatHand:  // Fingers straight and together, the thumb across the palm (as B).
      return {-2.5f, -11, 8, 60, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    case PosePreset::kFist:  // Fingers curled into the palm, the thumb across them (as S).
      return {30, 27, 28, 17, 0, 90, 95, 0, 76, 58, 0, 92, 95, 0, 90, 95};
    case PosePreset::kClaw:  // Knuckles straight, fingers bent at the middle joint, spread.
      return {10, 45, 40, 10, 10, 10, 90, 0, 10, 90, -5, 10, 90, -10, 10, 90};
    case PosePreset::kRest:
      break;
  }
  return {};
}

}  // namespace

std::string_view PresetName(PosePreset preset) {
  switch (preset) {
    case PosePreset::kRest:
      return "Rest";
    case PosePreset::kFlatHand:
      return "Flat hand";
    case PosePreset::kFist:
      return "Fist";
    case PosePreset::kClaw:
      return "Claw";
  }
  return "";
}

Phase WithPreset(const Phase& pose, PosePreset preset) {
  Phase out = pose;
  const Handshape shape = HandshapeOf(preset);
  for (size_t i = 0; i < shape.size(); ++i)
    out[kFirstHandshapeDof + static_cast<int>(i)] = shape[i];
  return out;
}

std::vector<std::string_view> DofGroups() {
  std::vector<std::string_view> groups;
  for (int i = 0; i < kDofCount; ++i) {
    const std::string_view g = GetDofInfo(i).group;
    if (groups.empty() || groups.back() != g) groups.push_back(g);
  }
  return groups;
}

Phase WithGroupFrom(const Phase& target, const Phase& source, std::string_view group) {
  Phase out = target;
  for (int i = 0; i < kDofCount; ++i) {
    if (GetDofInfo(i).group == group) out[i] = source[i];
  }
  return out;
}

}  // namespace dactyl::editor
