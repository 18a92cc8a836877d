// SPDX-License-Identifier: MIT
// A multisampled framebuffer to render into and read back as an Image:
// used by headless rendering and by window screenshots alike.
#ifndef DACTYL_GL_OFFSCREEN_TARGET_H_
#define DACTYL_GL_OFFSCREEN_TARGET_H_

#include <string>

#include "dactyl/gl/image.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

class OffscreenTarget {
 public:
  OffscreenTarget() = default;
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // (Re)creates the buffers; needs a current GL context. An error when the
  // framebuffer is incomplete.
  Problems Create(int width, int height, int samples);
  // Binds it for drawing and sets the viewport.
  void Bind() const;
  // Resolves the samples and reads the pixels, top row first.
  void Read(Image* image) const;
  int width() const { return width_; }
  int height() const { return height_; }
  // Frees the buffers (Create makes new ones).
  void Release();

 private:
  int width_ = 0, height_ = 0;
  unsigned msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;
};

// Reads the bound read framebuffer (for a window: the back buffer, before
// the swap) into `image`, top row first.
void ReadFramebuffer(int width, int height, Image* image);

// A window screenshot: reads the back buffer (before the swap) and writes
// it as a PNG.
Problems SaveBackBufferPng(int width, int height, const std::string& path);

}  // namespace dactyl::gl

#endif  // DACTYL_GL_OFFSCREEN_TARGET_H_
