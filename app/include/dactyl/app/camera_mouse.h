// SPDX-License-Identifier: MIT
// The camera's mouse, the same in every program that shows the hand: a
// left drag turns it, a right or middle drag pans, the wheel zooms.
#ifndef DACTYL_APP_CAMERA_MOUSE_H_
#define DACTYL_APP_CAMERA_MOUSE_H_

#include "dactyl/gl/camera.h"

struct GLFWwindow;

namespace dactyl::app {

// The pointer and buttons of one frame.
struct MouseFrame {
  double x = 0, y = 0;  // Window pixels, top-left origin.
  bool left = false, right = false, middle = false;
  float wheel = 0;  // Scroll steps since the last frame.
};

class CameraMouse {
 public:
  // Moves `camera` by one frame's mouse: by the pointer's motion since the
  // last frame while a button is held, and by the wheel. Only while
  // `active` (the pointer over the view, no panel wanting the mouse); the
  // pointer is followed either way, so a drag entering the view does not
  // jump. `view_height`: the view's height in pixels, which a drag across
  // turns the hand half a turn.
  void Apply(const MouseFrame& mouse, bool active, float view_height, gl::Camera* camera);

 private:
  bool started_ = false;
  double last_x_ = 0, last_y_ = 0;
};

// The window's buttons as the input queue handed them out this frame
// (app_window.h), the pointer where it was when one changed (else where it
// is now), with `wheel` steps gathered by the program's scroll callback.
MouseFrame ReadMouse(GLFWwindow* window, float wheel);

}  // namespace dactyl::app

#endif  // DACTYL_APP_CAMERA_MOUSE_H_
