// SPDX-License-Identifier: MIT
// Faster posing: a preset handshape for the thumb and fingers (the rest
// pose, a flat hand, a fist, a claw), and one part of the hand (a DOF
// group: the hand's place, the wrist, the thumb or one finger) taken from
// another phase, of this letter or another.
#ifndef DACTYL_EDITOR_POSE_PRESETS_H_
#define DACTYL_EDITOR_POSE_PRESETS_H_

#include <string_view>
#include <vector>

#include "dactyl/model/phase.h"

namespace dactyl::editor {

enum class PosePreset { kRest, kFlatHand, kFist, kClaw };
inline constexpr PosePreset kPosePresets[] = {PosePreset::kRest, PosePreset::kFlatHand,
                                              PosePreset::kFist, PosePreset::kClaw};

std::string_view PresetName(PosePreset preset);  // "Rest", "Flat hand", ...

// `pose` with its thumb and fingers in the preset's shape; the hand's place
// and the wrist stay as they are. Every value lies within its DOF's limits
// and the hold it makes has no contact between the fingers.
Phase WithPreset(const Phase& pose, PosePreset preset);

// The DOF groups of the Phase panel, in DOF order: "Hand", "Wrist",
// "Thumb", "Index", "Middle", "Ring", "Pinky".
std::vector<std::string_view> DofGroups();

// `target` with the DOFs of `group` (GetDofInfo(i).group) taken from
// `source` and every other DOF kept.
Phase WithGroupFrom(const Phase& target, const Phase& source, std::string_view group);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_POSE_PRESETS_H_
