// SPDX-License-Identifier: MIT
// The orientation indicator's axes from the preset views: the axis the
// camera looks along points out of the screen, the others lie in it.
#include "dactyl/app/orientation_gizmo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace dactyl::app {
namespace {

GizmoAxis Axis(const gl::Camera& camera, const std::string& label, bool mirrored = false) {
  for (const GizmoAxis& a : OrientationAxes(camera, mirrored)) {
    if (label == a.label) return a;
  }
  ADD_FAILURE() << "no axis " << label;
  return {};
}

TEST(OrientationGizmoTest, TheViewersViewFacesThePalm) {
  gl::Camera camera;
  camera.SetView(gl::View::kViewer);
  EXPECT_NEAR(Axis(camera, "viewer").depth, 1, 1e-4);  // At the camera.
  EXPECT_NEAR(std::hypot(Axis(camera, "viewer").x, Axis(camera, "viewer").y), 0, 1e-4);
  EXPECT_NEAR(Axis(camera, "up").y, -1, 1e-4);  // Up the screen.
  EXPECT_NEAR(Axis(camera, "thumb").x, 1, 1e-4);
  EXPECT_NEAR(Axis(camera, "thumb", true).x, -1, 1e-4);  // A left hand's thumb.
}

TEST(OrientationGizmoTest, TheSideAndTopViewsLookAlongTheirAxes) {
  gl::Camera camera;
  camera.SetView(gl::View::kSide);
  EXPECT_GT(std::abs(Axis(camera, "thumb").depth), 0.99f);
  EXPECT_GT(std::abs(Axis(camera, "viewer").x), 0.99f);  // Across the screen.
  EXPECT_NEAR(Axis(camera, "up").y, -1, 1e-3);
  camera.SetView(gl::View::kTop);
  EXPECT_GT(Axis(camera, "up").depth, 0.99f);  // Looking down on the fingertips.
  camera.SetView(gl::View::kSigner);
  EXPECT_LT(Axis(camera, "viewer").depth, -0.9f);  // The viewer is behind the hand.
}

}  // namespace
}  // namespace dactyl::app
