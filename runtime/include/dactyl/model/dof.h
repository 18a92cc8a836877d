// SPDX-License-Identifier: MIT
// The 21 degrees of freedom (DOFs) of the hand, in the order of the paper's
// gesture DTD.
//
// All zeros is the rest pose: a right hand, fingers straight up (+y) and
// together, palm facing the viewer (+z), thumb relaxed beside the index.
// Rotations are in degrees, hand_tx and hand_ty in centimetres. Flexion
// (`*_1x`, `*_2x`, `thumb_2x`) is positive toward the palm; `*_1z` is
// positive toward the thumb side (abduction for the index, adduction for the
// ring and pinky). docs/dofs.md gives every DOF's joint, axis, sign and
// limits with their sources.
#ifndef DACTYL_MODEL_DOF_H_
#define DACTYL_MODEL_DOF_H_

#include <optional>
#include <string_view>

namespace dactyl {

// Index of a DOF in a phase. The numeric values are the paper's order.
enum class Dof : int {
  kHandTx,
  kHandTy,
  kHandY,
  kWristZ,
  kWristX,
  kThumb1x,
  kThumb1y,
  kThumb1z,
  kThumb2x,
  kIndex1z,
  kIndex1x,
  kIndex2x,
  kMiddle1z,
  kMiddle1x,
  kMiddle2x,
  kRing1z,
  kRing1x,
  kRing2x,
  kPinky1z,
  kPinky1x,
  kPinky2x,
};

inline constexpr int kDofCount = 21;

enum class DofUnit { kDegrees, kCentimetres };

// What the editor, the loaders and the docs need to know about one DOF.
struct DofInfo {
  std::string_view name;  // Element name in the gesture XML ("index_1x").
  DofUnit unit;
  float min;               // Lower limit, in the DOF's unit.
  float max;               // Upper limit, in the DOF's unit. Rotations: the
                           // anatomical range (docs/dofs.md says where it is
                           // a modelling choice); translations: signing space.
  std::string_view group;  // "Hand", "Wrist", "Thumb", "Index", ...
  std::string_view label;  // Short human label ("Index MCP flexion").
};

// Information on DOF `i`, 0 <= i < kDofCount.
const DofInfo& GetDofInfo(int i);
inline const DofInfo& GetDofInfo(Dof dof) { return GetDofInfo(static_cast<int>(dof)); }

// The DOF with element name `name`, or nothing.
std::optional<int> FindDof(std::string_view name);

// "deg" or "cm".
std::string_view UnitSymbol(DofUnit unit);

}  // namespace dactyl

#endif  // DACTYL_MODEL_DOF_H_
