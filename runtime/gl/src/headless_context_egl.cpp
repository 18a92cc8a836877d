// SPDX-License-Identifier: MIT
// The headless context on EGL: Mesa's surfaceless platform, no config.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "dactyl/gl/headless_context.h"

namespace dactyl::gl {

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::Create() {
  Result<std::unique_ptr<HeadlessContext>> made;
  auto fail = [&](const char* what) {
    made.problems.AddError("", 0, what);
    return std::move(made);
  };
  if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    return fail("EGL has no EGL_MESA_platform_surfaceless (is Mesa's libegl-mesa0 installed?)");
  }
  EGLDisplay display =
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    return fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) failed");
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    return fail("eglInitialize failed");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return fail("eglBindAPI(EGL_OPENGL_API) failed");
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return fail("eglCreateContext (OpenGL 3.3 core, no config) failed");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    return fail("eglMakeCurrent without a surface failed");
  }
  std::unique_ptr<HeadlessContext> result(new HeadlessContext);
  result->display_ = display;
  result->context_ = context;
  made.value = std::move(result);
  return made;
}

HeadlessContext::~HeadlessContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

}  // namespace dactyl::gl
