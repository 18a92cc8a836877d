// SPDX-License-Identifier: MIT
// HandRenderer: draws the posed hand with OpenGL 3.3 core (through
// libepoxy): skin shaded with a key, a fill and a rim light (wrapped
// Blinn-Phong), a calm gradient background, an optional skeleton and
// joint-axis overlay, and a tint per segment (the editor highlights the
// selected joint and colliding segments with it). Nothing is allocated per
// frame.
#ifndef DACTYL_GL_HAND_RENDERER_H_
#define DACTYL_GL_HAND_RENDERER_H_

#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "dactyl/gl/camera.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/transform.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

struct RenderOptions {
  bool skeleton = false;    // Bones and joints drawn over the hand.
  bool joint_axes = false;  // Each node's x (red), y (green), z (blue) axes.
  bool mirror = false;      // Draw a left hand: mirrored across x = 0.
  bool background = true;   // Clear to the gradient (false: keep the frame).
  float opacity = 1;        // Below 1: a see-through "ghost" hand drawn over
                            // the frame (no depth writes, no clearing).
};

class HandRenderer {
 public:
  HandRenderer() = default;
  ~HandRenderer();
  HandRenderer(const HandRenderer&) = delete;
  HandRenderer& operator=(const HandRenderer&) = delete;

  // Uploads one mesh per node of `model` (meshes[i] may be empty). Needs a
  // current GL 3.3 context; an error saying what failed otherwise.
  Problems Init(const HandModel& model, const std::vector<Mesh>& meshes);

  // Draws the hand posed by `nodes` (model.node_count() transforms from
  // forward kinematics) into the bound framebuffer's viewport.
  void Draw(const Transform* nodes, const Camera& camera, int width, int height,
            const RenderOptions& options) {
    DrawInto(nodes, camera, 0, 0, width, height, options);
  }
  // The same into the rectangle (x, y, width, height) of the framebuffer
  // (GL's bottom-left origin), leaving the rest untouched.
  void DrawInto(const Transform* nodes, const Camera& camera, int x, int y, int width, int height,
                const RenderOptions& options);

  // Tints node `node`: rgb is the colour, a how strongly it replaces the
  // skin (0 none, 1 fully).
  void SetTint(int node, glm::vec4 rgba);
  void ClearTints();

  int triangle_count() const { return triangle_count_; }

 private:
  struct Part {
    unsigned vao = 0, vbo = 0, ibo = 0;
    int index_count = 0;
  };
  void DrawBackground();
  void DrawOverlay(const Transform* nodes, const glm::mat4& view_projection,
                   const RenderOptions& options);

  std::vector<Part> parts_;
  std::vector<glm::vec4> tints_;
  std::vector<float> overlay_vertices_;  // Sized once in Init.
  std::vector<int> parents_;
  std::vector<float> lengths_;
  unsigned skin_program_ = 0, background_program_ = 0, line_program_ = 0;
  unsigned background_vao_ = 0;
  unsigned overlay_vao_ = 0, overlay_vbo_ = 0;
  int triangle_count_ = 0;
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_HAND_RENDERER_H_
