// SPDX-License-Identifier: MIT
#include "dactyl/app/camera_mouse.h"

#include <gtest/gtest.h>

namespace dactyl::app {
namespace {

MouseFrame At(double x, double y) {
  MouseFrame m;
  m.x = x;
  m.y = y;
  return m;
}

TEST(CameraMouseTest, LeftDragTurnsRightAndMiddleDragPan) {
  for (int button = 0; button < 3; ++button) {
    gl::Camera camera;
    const gl::Camera before = camera;
    CameraMouse mouse;
    mouse.Apply(At(100, 100), true, 600, &camera);
    MouseFrame drag = At(160, 130);
    drag.left = button == 0;
    drag.right = button == 1;
    drag.middle = button == 2;
    mouse.Apply(drag, true, 600, &camera);
    if (button == 0) {
      EXPECT_NE(camera.yaw(), before.yaw());
      EXPECT_EQ(camera.target(), before.target());
    } else {
      // The player panned with the middle button, the editor did not.
      EXPECT_EQ(camera.yaw(), before.yaw()) << "button " << button;
      EXPECT_NE(camera.target(), before.target()) << "button " << button;
    }
  }
}

TEST(CameraMouseTest, OutsideTheViewNothingMovesButThePointerIsFollowed) {
  gl::Camera camera;
  const float yaw = camera.yaw();
  CameraMouse mouse;
  mouse.Apply(At(0, 0), false, 600, &camera);
  MouseFrame drag = At(300, 0);
  drag.left = true;
  drag.wheel = 2;
  mouse.Apply(drag, false, 600, &camera);  // Over a panel: ignored.
  EXPECT_EQ(camera.yaw(), yaw);
  EXPECT_EQ(camera.distance(), gl::Camera().distance());
  // Entering the view, the drag goes on from where the pointer is: no jump
  // by the 300 pixels moved outside.
  drag.x = 301;
  drag.wheel = 0;
  mouse.Apply(drag, true, 600, &camera);
  gl::Camera one_pixel;
  one_pixel.Orbit(1, 0, 600);
  EXPECT_FLOAT_EQ(camera.yaw(), one_pixel.yaw());
}

TEST(CameraMouseTest, TheWheelZooms) {
  gl::Camera camera;
  CameraMouse mouse;
  MouseFrame m = At(10, 10);
  m.wheel = 1;
  mouse.Apply(m, true, 600, &camera);
  EXPECT_LT(camera.distance(), gl::Camera().distance());
}

}  // namespace
}  // namespace dactyl::app
