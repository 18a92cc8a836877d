// SPDX-License-Identifier: MIT
#include "dactyl/gl/image_quad.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <string>

#include "shader.h"

namespace dactyl::gl {
namespace {

// Two triangles over the viewport, from gl_VertexID alone (no buffers);
// the image's first row at the top.
constexpr const char* kQuadVertex = R"(#version 330 core
out vec2 v_uv;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  v_uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kQuadFragment = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_image;
uniform float u_opacity;
out vec4 color;
void main() {
  vec4 texel = texture(u_image, v_uv);
  color = vec4(texel.rgb, texel.a * u_opacity);
}
)";

}  // namespace

ImageQuad::~ImageQuad() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (program_ != 0) glDeleteProgram(program_);
}

Problems ImageQuad::Upload(const Image& image) {
  Problems problems;
  if (program_ == 0) {
    std::string error;
    program_ = internal::CompileProgram(kQuadVertex, kQuadFragment, &error);
    if (program_ == 0) {
      problems.AddError("", 0, "cannot draw images: " + error);
      return problems;
    }
    u_opacity_ = glGetUniformLocation(program_, "u_opacity");
    glGenVertexArrays(1, &vao_);
  }
  GLint max_side = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_side);
  const Image fitted = Downscaled(image, std::max(1, int(max_side)));
  if (texture_ == 0) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, fitted.width, fitted.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, fitted.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (glGetError() != GL_NO_ERROR) {
    problems.AddError("", 0, "the GL refused the image's texture");
    width_ = height_ = 0;
    return problems;
  }
  width_ = image.width;
  height_ = image.height;
  return problems;
}

void ImageQuad::Draw(int x, int y, int width, int height, int clip_x, int clip_y, int clip_width,
                     int clip_height, float opacity) const {
  if (texture_ == 0 || width_ == 0 || width <= 0 || height <= 0) return;
  glViewport(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(clip_x, clip_y, clip_width, clip_height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(program_);
  glUniform1f(u_opacity_, std::clamp(opacity, 0.f, 1.f));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace dactyl::gl
