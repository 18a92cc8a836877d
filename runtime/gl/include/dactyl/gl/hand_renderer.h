// SPDX-License-Identifier: MIT
// HandRenderer: draws the posed hand with OpenGL 3.3 core (through
// libepoxy): skin shaded with a key, a fill and a rim light (wrapped
// Blinn-Phong), a calm gradient background, an optional skeleton and
// joint-axis overlay, and a tint per segment (the editor highlights the
// selected joint and colliding segments with it). Nothing is allocated per
// frame.
//
// The hand is drawn either as rigid segments (one mesh per node, moved by
// its node's transform) or, when a Skin is given, as one continuous mesh
// skinned on the GPU: the joints' transforms (PoseSkinJoints) go up as
// unit dual quaternions and the vertex shader blends them exactly as
// SkinVertices does on the CPU. A node's tint then colours the skin by the
// vertices' weights, fading across the joints around it. The skin's
// triangles that may fold (skin_folds.h) are drawn double-sided, the rest
// with their back faces culled: the same picture as all double-sided, at
// less cost.
#ifndef DACTYL_GL_HAND_RENDERER_H_
#define DACTYL_GL_HAND_RENDERER_H_

#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "dactyl/gl/camera.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"
#include "dactyl/model/transform.h"
#include "dactyl/problem.h"

namespace dactyl::gl {

// How the skin's back faces are drawn.
enum class SkinCulling {
  kWhereItCannotFold,  // Double-sided where it may fold, culled elsewhere.
  kNone,               // Every triangle double-sided (tests, benchmarks).
  kAll,                // Every back face culled: holes where the skin folds
                       // (the tests' control; a ghost is always drawn so).
};

struct RenderOptions {
  bool skeleton = false;    // Bones and joints drawn over the hand.
  bool joint_axes = false;  // Each node's x (red), y (green), z (blue) axes.
  bool mirror = false;      // Draw a left hand: mirrored across x = 0.
  bool background = true;   // Clear to the gradient (false: keep the frame).
  float opacity = 1;        // Below 1: a see-through "ghost" hand drawn over
                            // the frame (no depth writes, no clearing).
  bool segments = false;    // With a skin uploaded: draw the segments anyway.
  SkinCulling skin_culling = SkinCulling::kWhereItCannotFold;
};

class HandRenderer {
 public:
  HandRenderer() = default;
  ~HandRenderer();
  HandRenderer(const HandRenderer&) = delete;
  HandRenderer& operator=(const HandRenderer&) = delete;

  // Uploads one mesh per node of `model` (meshes[i] may be empty) and, when
  // `skin` is given, the skin too (bound to `model`, see skin.h), which is
  // then what Draw shows. Needs a current GL 3.3 context; an error saying
  // what failed otherwise (a skin that ValidateSkin rejects among them).
  Problems Init(const HandModel& model, const std::vector<Mesh>& meshes,
                const Skin* skin = nullptr);

  // Draws the hand posed by `nodes` (model.node_count() transforms from
  // forward kinematics) into the bound framebuffer's viewport: the skin
  // when one is uploaded and options.segments is false, else the segments.
  void Draw(const Transform* nodes, const Camera& camera, int width, int height,
            const RenderOptions& options) {
    DrawInto(nodes, camera, 0, 0, width, height, options);
  }
  // The same into the rectangle (x, y, width, height) of the framebuffer
  // (GL's bottom-left origin), leaving the rest untouched.
  void DrawInto(const Transform* nodes, const Camera& camera, int x, int y, int width, int height,
                const RenderOptions& options);

  // Clears the rectangle (x, y, width, height) of the framebuffer (GL's
  // bottom-left origin) to the background gradient, as DrawInto does
  // before the hand: what goes between the two (an image behind the hand)
  // is then drawn, and the hand over it with options.background false.
  void ClearInto(int x, int y, int width, int height);

  // Tints node `node`: rgb is the colour, a how strongly it replaces the
  // skin (0 none, 1 fully). On the skin a vertex takes the weighted blend of
  // the tints of the nodes its joints stand for (TintNodes).
  void SetTint(int node, glm::vec4 rgba);
  void ClearTints();

  bool has_skin() const { return skinned_; }
  // The triangles Draw shows by default: the skin's when there is one.
  int triangle_count() const { return has_skin() ? skin_triangle_count() : triangle_count_; }
  int segment_triangle_count() const { return triangle_count_; }
  int skin_triangle_count() const { return skin_.index_count / 3; }
  // Of those, the ones drawn double-sided (FoldingTriangles in skin_folds.h).
  int skin_double_sided_triangle_count() const { return skin_double_sided_indices_ / 3; }

 private:
  struct Part {
    unsigned vao = 0, vbo = 0, ibo = 0;
    int index_count = 0;
  };
  void DrawBackground();
  // Sets the camera, lights and opacity of the skin program `program`.
  void SetShading(unsigned program, const glm::mat4& view_projection, const glm::vec3& eye,
                  const glm::vec3& key, const glm::vec3& fill, float opacity);
  void DrawSegments(const Transform* nodes, const glm::mat4& mirror);
  void DrawSkin(const Transform* nodes, const glm::mat4& mirror, SkinCulling culling);
  Problems InitSkin(const HandModel& model, const Skin& skin);
  void DrawOverlay(const Transform* nodes, const glm::mat4& view_projection,
                   const RenderOptions& options);

  std::vector<Part> parts_;
  Part skin_;
  int skin_double_sided_indices_ = 0;  // The first ones in skin_'s index buffer.
  // The skin's joints, rest-pose FK and per-frame arrays (sized in Init).
  Skin skin_joints_;  // Only the joints: the mesh lives on the GPU.
  std::vector<Transform> rest_nodes_;
  std::vector<Transform> joint_transforms_;
  std::vector<glm::vec4> joint_real_, joint_dual_;  // (x, y, z, w) each.
  std::vector<int> tint_nodes_;                     // Per joint (TintNodes).
  std::vector<glm::vec4> joint_tints_;
  std::vector<glm::vec4> tints_;
  std::vector<float> overlay_vertices_;  // Sized once in Init.
  std::vector<int> parents_;
  std::vector<float> lengths_;
  unsigned skin_program_ = 0, background_program_ = 0, line_program_ = 0;
  bool skinned_ = false;          // A skin was uploaded.
  unsigned skinned_program_ = 0;  // Only with a skin.
  int u_real_ = -1, u_dual_ = -1, u_joint_tint_ = -1, u_amount_ = -1;
  unsigned skin_corrective_vbo_ = 0;  // The corrective shapes' offsets.
  unsigned background_vao_ = 0;
  unsigned overlay_vao_ = 0, overlay_vbo_ = 0;
  int triangle_count_ = 0;
};

}  // namespace dactyl::gl

#endif  // DACTYL_GL_HAND_RENDERER_H_
