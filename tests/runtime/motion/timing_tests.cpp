// SPDX-License-Identifier: MIT
#include "dactyl/motion/timing.h"

#include <gtest/gtest.h>

namespace dactyl {
namespace {

TEST(TimingTest, TheBiggestSingleDofDifferenceSetsTheTime) {
  TimingSettings t;
  t.rotation_speed = 400;
  t.min_transition = 0.05f;
  Phase a, b;
  b[Dof::kIndex1x] = 80;  // 0.2 s
  b[Dof::kWristX] = 40;   // 0.1 s
  b[Dof::kMiddle1x] = -20;
  int limiting = -2;
  EXPECT_FLOAT_EQ(TransitionDuration(a, b, t, &limiting), 0.2f);
  EXPECT_EQ(limiting, static_cast<int>(Dof::kIndex1x));
  // Symmetric, and the sum of the other DOFs does not matter.
  EXPECT_FLOAT_EQ(TransitionDuration(b, a, t), 0.2f);
}

TEST(TimingTest, TranslationsUseTheirOwnSpeed) {
  TimingSettings t;
  t.translation_speed = 20;
  t.rotation_speed = 1000;
  Phase a, b;
  b[Dof::kHandTx] = 6;   // 0.3 s at 20 cm/s
  b[Dof::kHandY] = 100;  // 0.1 s
  int limiting = -2;
  EXPECT_FLOAT_EQ(TransitionDuration(a, b, t, &limiting), 0.3f);
  EXPECT_EQ(limiting, static_cast<int>(Dof::kHandTx));
}

TEST(TimingTest, PerDofSpeedOverridesTheDefault) {
  TimingSettings t;
  t.rotation_speed = 400;
  t.dof_speeds[static_cast<int>(Dof::kWristX)] = 100;
  Phase a, b;
  b[Dof::kWristX] = 40;
  b[Dof::kIndex1x] = 80;
  int limiting = -2;
  EXPECT_FLOAT_EQ(TransitionDuration(a, b, t, &limiting), 0.4f);
  EXPECT_EQ(limiting, static_cast<int>(Dof::kWristX));
  EXPECT_FLOAT_EQ(t.SpeedOf(static_cast<int>(Dof::kIndex1x)), 400);
}

TEST(TimingTest, ShortMovesTakeTheFloor) {
  TimingSettings t;
  t.min_transition = 0.08f;
  Phase a, b;
  b[Dof::kIndex1x] = 1;
  int limiting = -2;
  EXPECT_FLOAT_EQ(TransitionDuration(a, b, t, &limiting), 0.08f);
  EXPECT_EQ(limiting, -1);
  EXPECT_FLOAT_EQ(TransitionDuration(a, a, t), 0.08f);
}

}  // namespace
}  // namespace dactyl
