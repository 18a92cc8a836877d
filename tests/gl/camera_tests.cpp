// SPDX-License-Identifier: MIT
#include "dactyl/gl/camera.h"

#include <gtest/gtest.h>

namespace dactyl::gl {
namespace {

TEST(CameraTest, PresetViewsLookFromTheirSide) {
  Camera c;
  EXPECT_GT(c.Eye().z, 0.5f);  // The viewer faces the palm (+z).
  c.SetView(View::kSigner);
  EXPECT_LT(c.Eye().z, -0.4f);                    // From behind the hand,
  EXPECT_GT(c.Eye().y, Camera::kTargetY + 0.1f);  // over the shoulder.
  c.SetView(View::kSide);
  EXPECT_GT(c.Eye().x, 0.5f);  // From the thumb side.
  c.SetView(View::kTop);
  EXPECT_GT(c.Eye().y, Camera::kTargetY + 0.6f);
  EXPECT_EQ(ParseView("side"), View::kSide);
  EXPECT_FALSE(ParseView("behind").has_value());
}

TEST(CameraTest, OrbitTurnsAndClampsThePitch) {
  Camera c;
  c.Orbit(-400, 0, 800);  // Drag left by half the height: 90 degrees.
  EXPECT_NEAR(c.yaw(), 90, 1e-4);
  c.Orbit(0, 100000, 800);
  EXPECT_LE(c.pitch(), 89.f);
  c.SetView(View::kViewer);
  EXPECT_EQ(c.yaw(), 0);
  EXPECT_EQ(c.pitch(), 0);
}

TEST(CameraTest, ZoomStaysInRange) {
  Camera c;
  const float d = c.distance();
  c.Zoom(1);
  EXPECT_LT(c.distance(), d);
  c.Zoom(1000);
  EXPECT_GE(c.distance(), 0.15f);
  c.Zoom(-1000);
  EXPECT_LE(c.distance(), 3.f);
}

TEST(CameraTest, PanMovesTheTargetInTheViewPlane) {
  Camera c;
  c.Pan(100, 0, 800);
  EXPECT_LT(c.target().x, 0);  // Drag right: the scene follows the mouse.
  EXPECT_NEAR(c.target().z, 0, 1e-6);
}

}  // namespace
}  // namespace dactyl::gl
