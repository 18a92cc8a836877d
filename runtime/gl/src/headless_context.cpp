// SPDX-License-Identifier: MIT
// What every headless context shares; making one is
// headless_context_egl.cpp's (Linux) or headless_context_glfw.cpp's (where
// EGL is missing: Windows).
#include <epoxy/gl.h>

#include <string>

#include "dactyl/gl/headless_context.h"

namespace dactyl::gl {

std::string HeadlessContext::Version() const {
  return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

std::string HeadlessContext::Renderer() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace dactyl::gl
