// SPDX-License-Identifier: MIT
// Presets and a part pasted from another phase: within the limits, free of
// contacts, and touching only what they name.
#include "dactyl/editor/pose_presets.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "test_util.h"

namespace dactyl::editor {
namespace {

Phase Turned() {
  Phase p;
  p[Dof::kHandTx] = 5;
  p[Dof::kHandY] = -40;
  p[Dof::kWristX] = 30;
  p[Dof::kIndex1x] = 45;
  return p;
}

TEST(PosePresetsTest, EveryPresetIsWithinTheLimitsAndFreeOfContacts) {
  const HandModel model = testing::LoadBundledHand();
  const CollisionModel collisions(model);
  std::vector<Transform> nodes(model.node_count());
  std::vector<Contact> contacts;
  for (PosePreset preset : kPosePresets) {
    const Phase pose = WithPreset(Phase{}, preset);
    EXPECT_TRUE(IsWithinLimits(pose)) << PresetName(preset);
    ASSERT_TRUE(ComputeForwardKinematics(model, pose, nodes.data(), model.node_count()));
    collisions.Check(nodes.data(), kDefaultCollisionTolerance, &contacts);
    EXPECT_TRUE(contacts.empty()) << PresetName(preset) << ": " << contacts.size() << " contacts";
  }
}

TEST(PosePresetsTest, PresetsShapeTheFingersAndKeepThePlaceAndTheWrist) {
  const Phase turned = Turned();
  const Phase fist = WithPreset(turned, PosePreset::kFist);
  EXPECT_EQ(fist[Dof::kHandTx], 5);
  EXPECT_EQ(fist[Dof::kHandY], -40);
  EXPECT_EQ(fist[Dof::kWristX], 30);
  EXPECT_GT(fist[Dof::kIndex1x], 80);
  EXPECT_GT(fist[Dof::kPinky2x], 80);
  const Phase rest = WithPreset(turned, PosePreset::kRest);
  EXPECT_EQ(rest[Dof::kIndex1x], 0);
  EXPECT_EQ(rest[Dof::kWristX], 30);
  // The four shapes are four different hands.
  for (PosePreset a : kPosePresets) {
    for (PosePreset b : kPosePresets) {
      if (a != b) EXPECT_NE(WithPreset(turned, a), WithPreset(turned, b));
    }
  }
}

TEST(PosePresetsTest, AGroupIsTakenFromTheSourceAndNothingElse) {
  const Phase target = Turned();
  const Phase source = WithPreset(Phase{}, PosePreset::kFist);
  const Phase pasted = WithGroupFrom(target, source, "Thumb");
  for (int i = 0; i < kDofCount; ++i) {
    const bool thumb = GetDofInfo(i).group == "Thumb";
    EXPECT_EQ(pasted[i], thumb ? source[i] : target[i]) << GetDofInfo(i).name;
  }
  EXPECT_EQ(WithGroupFrom(target, source, "Index")[Dof::kIndex1x], 90);
  EXPECT_EQ(WithGroupFrom(target, source, "Wrist")[Dof::kWristX], 0);
  EXPECT_EQ(WithGroupFrom(target, source, "Wrist")[Dof::kHandY], -40);  // Hand, not wrist.
  EXPECT_EQ(WithGroupFrom(target, source, "no such part"), target);
}

TEST(PosePresetsTest, TheGroupsAreThePanelsSevenInDofOrder) {
  const std::vector<std::string_view> groups = DofGroups();
  const std::vector<std::string_view> expected = {"Hand",   "Wrist", "Thumb", "Index",
                                                  "Middle", "Ring",  "Pinky"};
  EXPECT_EQ(groups, expected);
}

}  // namespace
}  // namespace dactyl::editor
