// SPDX-License-Identifier: MIT
#include "dactyl/app/camera_mouse.h"

#include <GLFW/glfw3.h>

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
  glfwGetCursorPos(window, &m.x, &m.y);
  m.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  m.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  m.middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  m.wheel = wheel;
  return m;
}

}  // namespace dactyl::app
