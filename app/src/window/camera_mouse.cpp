// SPDX-License-Identifier: MIT
#include "dactyl/app/camera_mouse.h"

#include <GLFW/glfw3.h>

#include "dactyl/app/app_window.h"

namespace dactyl::app {

void CameraMouse::Apply(const MouseFrame& mouse, bool active, float view_height,
                        gl::Camera* camera) {
  if (!started_) {
    started_ = true;
    last_x_ = mouse.x;
    last_y_ = mouse.y;
  }
  const float dx = static_cast<float>(mouse.x - last_x_);
  const float dy = static_cast<float>(mouse.y - last_y_);
  last_x_ = mouse.x;
  last_y_ = mouse.y;
  if (!active) return;
  if (mouse.left) {
    camera->Orbit(dx, dy, view_height);
  } else if (mouse.right || mouse.middle) {
    camera->Pan(dx, dy, view_height);
  }
  if (mouse.wheel != 0) camera->Zoom(mouse.wheel);
}

MouseFrame ReadMouse(GLFWwindow* window, float wheel) {
  MouseFrame m;
  // The buttons as the input queue handed them out this frame, and, when
  // one changed, the pointer where it was then (a press during a slow
  // frame lands where it was made); else the pointer now.
  const QueuedButtons queued = ReadQueuedButtons();
  if (queued.changed) {
    m.x = queued.x;
    m.y = queued.y;
  } else {
    glfwGetCursorPos(window, &m.x, &m.y);
  }
  m.left = queued.down[0];
  m.right = queued.down[1];
  m.middle = queued.down[2];
  m.wheel = wheel;
  return m;
}

}  // namespace dactyl::app
