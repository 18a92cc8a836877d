// SPDX-License-Identifier: MIT
// ImageQuad: an RGBA image uploaded as an OpenGL texture and drawn as a
// flat rectangle over what the framebuffer holds, see-through by an
// opacity (the editor's reference photos). Needs a current GL 3.3 context
// for everything but the accessors.
#ifndef DACTYL_GL_IMAGE_QUAD_H_
#define DACTYL_GL_IMAGE_QUAD_H_

#include "dactyl/gl/image.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

class ImageQuad {
 public:
  ImageQuad() = default;
  ~ImageQuad();
  ImageQuad(const ImageQuad&) = delete;
  ImageQuad& operator=(const ImageQuad&) = delete;

  // Uploads `image` (replacing what was uploaded), at most as large as the
  // GL allows (shrunk first when larger); an error when the GL refuses.
  Problems Upload(const Image& image);
  // The size of the image last given to Upload (before any shrinking), in
  // pixels; 0 before.
  int width() const { return width_; }
  int height() const { return height_; }

  // Draws the image stretched over the rectangle (x, y, width, height) of
  // the framebuffer (GL's bottom-left origin, pixels; it may reach past the
  // clip), only inside the clip rectangle (clip_x, clip_y, clip_width,
  // clip_height), blended over what is there with `opacity` (0..1).
  void Draw(int x, int y, int width, int height, int clip_x, int clip_y, int clip_width,
            int clip_height, float opacity) const;

 private:
  unsigned texture_ = 0, program_ = 0, vao_ = 0;
  int u_opacity_ = -1;
  int width_ = 0, height_ = 0;
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_IMAGE_QUAD_H_
