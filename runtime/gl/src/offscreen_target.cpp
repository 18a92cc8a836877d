// SPDX-License-Identifier: MIT
#include "dactyl/gl/offscreen_target.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace dactyl::gl {
namespace {

// A framebuffer of one RGBA8 colour buffer, one sample a pixel, bound for
// drawing (the resolve target of a multisampled one). True when complete.
bool MakeColorFramebuffer(int width, int height, GLuint* fbo, GLuint* color) {
  glGenFramebuffers(1, fbo);
  glGenRenderbuffers(1, color);
  glBindRenderbuffer(GL_RENDERBUFFER, *color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, *fbo);
  glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *color);
  return glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

}  // namespace

OffscreenTarget::~OffscreenTarget() { Release(); }

void OffscreenTarget::Release() {
  if (msaa_fbo_ == 0) return;
  glDeleteFramebuffers(1, &msaa_fbo_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(1, &msaa_color_);
  glDeleteRenderbuffers(1, &msaa_depth_);
  glDeleteRenderbuffers(1, &resolve_color_);
  msaa_fbo_ = resolve_fbo_ = msaa_color_ = msaa_depth_ = resolve_color_ = 0;
}

Problems OffscreenTarget::Create(int width, int height, int samples) {
  Release();
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 0, int(max_samples));
  width_ = width;
  height_ = height;
  glGenFramebuffers(1, &msaa_fbo_);
  glGenRenderbuffers(1, &msaa_color_);
  glGenRenderbuffers(1, &msaa_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  ok = MakeColorFramebuffer(width, height, &resolve_fbo_, &resolve_color_) && ok;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  Problems problems;
  if (!ok) problems.AddError("", 0, "the offscreen framebuffer is incomplete");
  return problems;
}

void OffscreenTarget::Bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::Read(Image* image) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  ReadFramebuffer(width_, height_, image);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ReadFramebuffer(int width, int height, Image* image) {
  image->width = width;
  image->height = height;
  image->rgba.resize(size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image->rgba.data());
  // GL's rows run bottom to top.
  const size_t row = size_t(width) * 4;
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(image->rgba.begin() + y * row, image->rgba.begin() + (y + 1) * row,
                     image->rgba.begin() + (height - 1 - y) * row);
  }
  // The framebuffer's alpha is not meaningful for a picture.
  for (size_t i = 3; i < image->rgba.size(); i += 4) image->rgba[i] = 255;
}

Problems SaveBackBufferPng(int width, int height, const std::string& path) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  GLint sample_buffers = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sample_buffers);
  Image image;
  if (sample_buffers == 0) {
    ReadFramebuffer(width, height, &image);
    return WritePng(path, image);
  }
  // A multisampled back buffer read as it is gives one sample a pixel
  // (Mesa): hard edges, not the picture the swap shows. A blit resolves
  // the samples into a plain framebuffer, which is read.
  GLuint fbo = 0, color = 0;
  MakeColorFramebuffer(width, height, &fbo, &color);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  ReadFramebuffer(width, height, &image);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &color);
  return WritePng(path, image);
}

}  // namespace dactyl::gl
