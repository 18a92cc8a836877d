// SPDX-License-Identifier: MIT
// An OpenGL context without any visible window: on Linux EGL on Mesa's
// surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA), no config, no X
// server; where EGL is missing (Windows) a hidden GLFW window. Either way
// an OpenGL 3.3+ core context made current on the calling thread.
// Rendering goes into an OffscreenTarget.
#ifndef DACTYL_GL_HEADLESS_CONTEXT_H_
#define DACTYL_GL_HEADLESS_CONTEXT_H_

#include <memory>
#include <string>

#include "dactyl/problem.h"

namespace dactyl::gl {

class HeadlessContext {
 public:
  // Creates and makes current a context; no value, and an error saying
  // what failed, when the machine has no usable EGL (or window system).
  static Result<std::unique_ptr<HeadlessContext>> Create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // "4.5 (Core Profile) Mesa 22.3.6" and "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string Version() const;
  std::string Renderer() const;

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;  // The EGLDisplay; unused with GLFW.
  void* context_ = nullptr;  // The EGLContext, or the hidden GLFWwindow.
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_HEADLESS_CONTEXT_H_
