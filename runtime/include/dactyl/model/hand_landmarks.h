// SPDX-License-Identifier: MIT
// The hand's 21 landmarks in MediaPipe Hands' layout, from forward
// kinematics: the wrist; the thumb's CMC, MCP, IP and tip; and each
// finger's MCP, PIP, DIP and tip, index to pinky (docs/file-formats.md,
// "Hand landmarks"). What a photo's landmarks are compared with.
#ifndef DACTYL_MODEL_HAND_LANDMARKS_H_
#define DACTYL_MODEL_HAND_LANDMARKS_H_

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/transform.h"

namespace dactyl {

inline constexpr int kLandmarkCount = 21;
using Landmarks = std::array<Vec3, kLandmarkCount>;

// "wrist", "thumb_cmc", "thumb_mcp", "thumb_ip", "thumb_tip", "index_mcp",
// ..., "pinky_tip".
std::string_view LandmarkName(int landmark);
// The fingertips' landmarks (thumb, index, middle, ring, pinky).
inline constexpr std::array<int, 5> kTipLandmarks = {4, 8, 12, 16, 20};

// Where each landmark sits on a model: a node's joint, or the far end of
// its segment (the tips).
class LandmarkMap {
 public:
  // False (and why in *error) when the model lacks one of the nodes
  // ("palm", "thumb_1" .. "pinky_3").
  bool Init(const HandModel& model, std::string* error);
  // The landmarks of the pose whose FK is `nodes`, in model space.
  Landmarks Compute(const Transform* nodes) const;
  // The same from the pose itself: its FK into `nodes` (the caller's
  // buffer, kept from one call to the next), then Compute.
  Landmarks Of(const HandModel& model, const Phase& pose, std::vector<Transform>* nodes) const;

 private:
  std::array<int, kLandmarkCount> node_{};
  std::array<float, kLandmarkCount> along_{};  // Metres along the node's +y.
};

}  // namespace dactyl

#endif  // DACTYL_MODEL_HAND_LANDMARKS_H_
