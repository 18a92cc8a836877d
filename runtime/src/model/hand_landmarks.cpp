// SPDX-License-Identifier: MIT
#include "dactyl/model/hand_landmarks.h"

#include "dactyl/model/forward_kinematics.h"

namespace dactyl {
namespace {

constexpr std::array<std::string_view, kLandmarkCount> kNames = {
    "wrist",     "thumb_cmc", "thumb_mcp",  "thumb_ip",   "thumb_tip",  "index_mcp",  "index_pip",
    "index_dip", "index_tip", "middle_mcp", "middle_pip", "middle_dip", "middle_tip", "ring_mcp",
    "ring_pip",  "ring_dip",  "ring_tip",   "pinky_mcp",  "pinky_pip",  "pinky_dip",  "pinky_tip"};
constexpr std::array<std::string_view, 5> kDigits = {"thumb", "index", "middle", "ring", "pinky"};

}  // namespace

std::string_view LandmarkName(int landmark) { return kNames[landmark]; }

bool LandmarkMap::Init(const HandModel& model, std::string* error) {
  auto find = [&](const std::string& name, int* node) {
    *node = model.FindNode(name);
    if (*node < 0) *error = "the hand model has no node '" + name + "' for the landmarks";
    return *node >= 0;
  };
  if (!find("palm", &node_[0])) return false;
  along_[0] = 0;
  // Each digit: its three segments' joints, then the last one's far end.
  for (int d = 0; d < 5; ++d) {
    for (int k = 0; k < 4; ++k) {
      const int landmark = 1 + 4 * d + k;
      const std::string node = std::string(kDigits[d]) + "_" + std::to_string(k < 3 ? k + 1 : 3);
      if (!find(node, &node_[landmark])) return false;
      along_[landmark] = k < 3 ? 0.f : model.nodes()[node_[landmark]].length;
    }
  }
  return true;
}

Landmarks LandmarkMap::Of(const HandModel& model, const Phase& pose,
                          std::vector<Transform>* nodes) const {
  nodes->resize(model.node_count());
  ComputeForwardKinematics(model, pose, nodes->data(), model.node_count());
  return Compute(nodes->data());
}

Landmarks LandmarkMap::Compute(const Transform* nodes) const {
  Landmarks out;
  for (int i = 0; i < kLandmarkCount; ++i) out[i] = nodes[node_[i]].Apply({0, along_[i], 0});
  return out;
}

}  // namespace dactyl
