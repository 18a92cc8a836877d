// SPDX-License-Identifier: MIT
#include "dactyl/model/dof.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dactyl/model/phase.h"

namespace dactyl {
namespace {

TEST(DofTest, NamesFollowThePapersOrder) {
  const char* expected[kDofCount] = {
      "hand_tx",   "hand_ty",  "hand_y",   "wrist_z",  "wrist_x",  "thumb_1x",  "thumb_1y",
      "thumb_1z",  "thumb_2x", "index_1z", "index_1x", "index_2x", "middle_1z", "middle_1x",
      "middle_2x", "ring_1z",  "ring_1x",  "ring_2x",  "pinky_1z", "pinky_1x",  "pinky_2x"};
  for (int i = 0; i < kDofCount; ++i) {
    EXPECT_EQ(GetDofInfo(i).name, expected[i]);
    EXPECT_EQ(FindDof(expected[i]), i);
  }
  EXPECT_EQ(static_cast<int>(Dof::kPinky2x), kDofCount - 1);
  EXPECT_FALSE(FindDof("index_3x").has_value());
  EXPECT_FALSE(FindDof("").has_value());
}

TEST(DofTest, UnitsAreCentimetresForTranslationsAndDegreesElsewhere) {
  for (int i = 0; i < kDofCount; ++i) {
    const bool translation = i == 0 || i == 1;
    EXPECT_EQ(GetDofInfo(i).unit, translation ? DofUnit::kCentimetres : DofUnit::kDegrees)
        << GetDofInfo(i).name;
  }
}

TEST(DofTest, RestPoseIsInsideEveryLimit) {
  for (int i = 0; i < kDofCount; ++i) {
    const DofInfo& info = GetDofInfo(i);
    EXPECT_LE(info.min, 0.f) << info.name;
    EXPECT_GT(info.max, 0.f) << info.name;
  }
  EXPECT_TRUE(IsWithinLimits(Phase{}));
}

TEST(DofTest, LimitsRejectValuesOutside) {
  Phase p;
  p[Dof::kIndex1x] = 100;
  EXPECT_TRUE(IsWithinLimits(p));
  p[Dof::kIndex1x] = 100.5f;
  EXPECT_FALSE(IsWithinLimits(p));
  p[Dof::kIndex1x] = std::nanf("");
  EXPECT_FALSE(IsWithinLimits(p));
}

TEST(DofTest, FingerFlexionReachesAFist) {
  // A closed fist needs MCP and PIP flexion near 90 degrees on every finger.
  for (Dof d : {Dof::kIndex1x, Dof::kIndex2x, Dof::kMiddle1x, Dof::kMiddle2x, Dof::kRing1x,
                Dof::kRing2x, Dof::kPinky1x, Dof::kPinky2x}) {
    EXPECT_GE(GetDofInfo(d).max, 90.f) << GetDofInfo(d).name;
  }
}

}  // namespace
}  // namespace dactyl
