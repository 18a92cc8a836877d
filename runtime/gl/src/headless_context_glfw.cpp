// SPDX-License-Identifier: MIT
// The headless context where EGL is missing (Windows: WGL needs a window):
// a hidden 16 x 16 GLFW window whose OpenGL 3.3 core context is made
// current; rendering goes into an OffscreenTarget, never to the window.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "dactyl/gl/headless_context.h"

namespace dactyl::gl {
namespace {

// "WHAT: GLFW's last error".
std::string WithGlfwError(const char* what) {
  const char* description = nullptr;
  glfwGetError(&description);
  return std::string(what) + ": " + (description != nullptr ? description : "unknown error");
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::Create() {
  Result<std::unique_ptr<HeadlessContext>> made;
  // GLFW may be running already (the editor's window): glfwInit is then a
  // no-op, and the hidden window is one more of its windows.
  if (!glfwInit()) {
    made.problems.AddError("", 0, WithGlfwError("cannot start GLFW for a hidden window"));
    return made;
  }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_FOCUSED, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(16, 16, "dactyl (headless)", nullptr, nullptr);
  glfwDefaultWindowHints();
  if (window == nullptr) {
    made.problems.AddError("", 0,
                           WithGlfwError("cannot create a hidden window with OpenGL 3.3 core"));
    return made;
  }
  glfwMakeContextCurrent(window);
  std::unique_ptr<HeadlessContext> result(new HeadlessContext);
  result->context_ = window;
  made.value = std::move(result);
  return made;
}

// GLFW itself stays up: another window (the editor's) may still need it,
// and the process's exit ends it.
HeadlessContext::~HeadlessContext() {
  GLFWwindow* window = static_cast<GLFWwindow*>(context_);
  if (glfwGetCurrentContext() == window) glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(window);
}

}  // namespace dactyl::gl
