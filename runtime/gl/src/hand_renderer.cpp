// SPDX-License-Identifier: MIT
#include "dactyl/gl/hand_renderer.h"

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin_folds.h"

#include "shader.h"

namespace dactyl::gl {
namespace {

// The skin's albedo (linear RGB) where nothing else is given.
constexpr float kSkinTone[3] = {kSkinAlbedo.x, kSkinAlbedo.y, kSkinAlbedo.z};

// Segments: each drawn rigidly by its node's transform (u_model).
constexpr const char* kSkinVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
uniform vec3 u_albedo;
uniform vec4 u_tint;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_albedo;
out vec4 v_tint;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_position = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_albedo = u_albedo;
  v_tint = vec4(u_tint.rgb * u_tint.a, u_tint.a);
  gl_Position = u_view_projection * world;
}
)";

// The skin: dual-quaternion skinning as SkinVertices (skin.cpp) does it,
// after adding the corrective shapes' offsets (a_offset[c], a_normal_offset[c])
// by their amounts at the pose (u_amount[c], 0 for those the skin lacks).
// Each joint's unit dual quaternion arrives as u_real[j] and u_dual[j],
// (x, y, z, w) each; a vertex blends those of its joints by weight, flipping
// any whose rotation lies in the other hemisphere from its first
// influence's, normalises the blend and moves the bind-pose position and
// normal with it. u_model is only the mirror. A vertex's tint is the
// weighted blend of its joints' tints (premultiplied: rgb * a, a).
static_assert(kMaxSkinJoints == 64, "the skinning shader's arrays hold kMaxSkinJoints");
static_assert(kMaxSkinCorrectives == 4, "the skinning shader holds kMaxSkinCorrectives");
constexpr const char* kSkinnedVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_albedo;
layout(location = 3) in vec4 a_weights;
layout(location = 4) in uvec4 a_joints;
layout(location = 5) in vec3 a_offset[4];
layout(location = 9) in vec3 a_normal_offset[4];
uniform float u_amount[4];
uniform vec4 u_real[64];
uniform vec4 u_dual[64];
uniform vec4 u_joint_tint[64];
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_albedo;
out vec4 v_tint;
vec3 Rotate(vec4 q, vec3 v) {
  vec3 c = 2.0 * cross(q.xyz, v);
  return v + c * q.w + cross(q.xyz, c);
}
void main() {
  vec4 real = vec4(0.0);
  vec4 dual = vec4(0.0);
  vec4 first = vec4(0.0);
  bool have_first = false;
  vec4 tint = vec4(0.0);
  for (int k = 0; k < 4; ++k) {
    float w = a_weights[k];
    if (w <= 0.0) continue;
    int j = int(a_joints[k]);
    vec4 r = u_real[j];
    if (!have_first) {
      first = r;
      have_first = true;
    }
    float s = dot(r, first) < 0.0 ? -w : w;
    real += s * r;
    dual += s * u_dual[j];
    tint += w * u_joint_tint[j];
  }
  vec3 position = a_position;
  vec3 normal = a_normal;
  for (int c = 0; c < 4; ++c) {
    position += u_amount[c] * a_offset[c];
    normal += u_amount[c] * a_normal_offset[c];
  }
  float len = length(real);
  if (len > 0.0) {
    real /= len;
    dual /= len;
    // Translation: the vector part of 2 * dual * conj(real).
    vec3 t = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
    position = Rotate(real, position) + t;
    normal = Rotate(real, normal);
  }
  vec4 world = u_model * vec4(position, 1.0);
  v_position = world.xyz;
  v_normal = u_normal_matrix * normal;
  v_albedo = a_albedo;
  v_tint = tint;
  gl_Position = u_view_projection * world;
}
)";

// Skin: a wrapped diffuse term (light bleeds a little past the terminator,
// as through skin), Blinn-Phong highlights, a sky/ground ambient and a rim.
// Lights follow the camera, so every view of the hand is lit alike.
constexpr const char* kSkinFragment = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec3 v_albedo;
in vec4 v_tint;  // Premultiplied: rgb * a, a.
uniform vec3 u_eye;
uniform vec3 u_key_direction;
uniform vec3 u_fill_direction;
uniform float u_opacity;
out vec4 o_color;
vec3 ToSrgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_position);
  // A back face seen is a fold (its vertices' normals still face the eye:
  // shade it as the skin around it) or the inside of the skin (turn its
  // normal toward the eye).
  if (!gl_FrontFacing && dot(n, v) < 0.0) n = -n;
  vec3 albedo = v_albedo * (1.0 - v_tint.a) + v_tint.rgb;
  const float wrap = 0.35;
  float key = max((dot(n, u_key_direction) + wrap) / (1.0 + wrap), 0.0);
  float fill = max((dot(n, u_fill_direction) + wrap) / (1.0 + wrap), 0.0);
  vec3 h = normalize(u_key_direction + v);
  float specular = pow(max(dot(n, h), 0.0), 40.0) * 0.18;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.22;
  vec3 ambient = mix(vec3(0.20, 0.17, 0.16), vec3(0.30, 0.32, 0.36), n.y * 0.5 + 0.5);
  vec3 color = albedo * (ambient + 0.85 * key * vec3(1.0, 0.97, 0.92) +
                         0.30 * fill * vec3(0.85, 0.90, 1.0));
  color += vec3(specular) + rim * vec3(0.9, 0.85, 0.8);
  o_color = vec4(ToSrgb(color), u_opacity);
}
)";

constexpr const char* kBackgroundVertex = R"(#version 330 core
out float v_height;
void main() {
  // One triangle covering the screen.
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  v_height = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 0.999, 1.0);
}
)";

constexpr const char* kBackgroundFragment = R"(#version 330 core
in float v_height;
out vec4 o_color;
void main() {
  vec3 bottom = vec3(0.74, 0.77, 0.81);
  vec3 top = vec3(0.93, 0.94, 0.96);
  o_color = vec4(mix(bottom, top, v_height), 1.0);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view_projection;
out vec3 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  gl_PointSize = 7.0;
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec3 v_color;
out vec4 o_color;
void main() { o_color = vec4(v_color, 1.0); }
)";

// Overlay vertices per node: a bone (2), a joint point (1), three axes (6).
constexpr int kOverlayVerticesPerNode = 9;
constexpr int kFloatsPerOverlayVertex = 6;
constexpr float kAxisLength = 0.012f;

glm::mat4 ToMat4(const Transform& t) {
  return glm::mat4(t.x.x, t.x.y, t.x.z, 0, t.y.x, t.y.y, t.y.z, 0, t.z.x, t.z.y, t.z.z, 0, t.t.x,
                   t.t.y, t.t.z, 1);
}

// One vertex of the skin as uploaded.
struct SkinVertex {
  float position[3];
  float normal[3];
  float albedo[3];
  float weights[kMaxSkinInfluences];
  uint8_t joints[kMaxSkinInfluences];
};

// Rotation quaternions go to the shader as (x, y, z, w).
glm::vec4 ShaderQuat(const float* wxyz) { return {wxyz[1], wxyz[2], wxyz[3], wxyz[0]}; }

void PutVertex(float* out, glm::vec3 p, glm::vec3 color) {
  out[0] = p.x;
  out[1] = p.y;
  out[2] = p.z;
  out[3] = color.r;
  out[4] = color.g;
  out[5] = color.b;
}

// Makes a vertex array with `vertex_bytes` of vertices and `indices` in
// buffers of its own, left bound for its attributes to be set.
void UploadBuffers(unsigned* vao, unsigned* vbo, unsigned* ibo, const void* vertices,
                   size_t vertex_bytes, const std::vector<uint32_t>& indices) {
  glGenVertexArrays(1, vao);
  glGenBuffers(1, vbo);
  glGenBuffers(1, ibo);
  glBindVertexArray(*vao);
  glBindBuffer(GL_ARRAY_BUFFER, *vbo);
  glBufferData(GL_ARRAY_BUFFER, vertex_bytes, vertices, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, *ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(uint32_t), indices.data(),
               GL_STATIC_DRAW);
}

}  // namespace

HandRenderer::~HandRenderer() {
  for (Part& p : parts_) {
    glDeleteVertexArrays(1, &p.vao);
    glDeleteBuffers(1, &p.vbo);
    glDeleteBuffers(1, &p.ibo);
  }
  if (skin_program_ != 0) {
    // Names never made are 0, which GL ignores.
    glDeleteVertexArrays(1, &skin_.vao);
    glDeleteBuffers(1, &skin_.vbo);
    glDeleteBuffers(1, &skin_.ibo);
    glDeleteBuffers(1, &skin_corrective_vbo_);
    glDeleteProgram(skinned_program_);
    glDeleteProgram(skin_program_);
    glDeleteProgram(background_program_);
    glDeleteProgram(line_program_);
    glDeleteVertexArrays(1, &background_vao_);
    glDeleteVertexArrays(1, &overlay_vao_);
    glDeleteBuffers(1, &overlay_vbo_);
  }
}

Problems HandRenderer::Init(const HandModel& model, const std::vector<Mesh>& meshes,
                            const Skin* skin) {
  Problems problems;
  if (static_cast<int>(meshes.size()) != model.node_count()) {
    problems.AddError("", 0, "one mesh per hand-model node is needed");
    return problems;
  }
  std::string why;
  if (skin != nullptr && !ValidateSkin(*skin, model, &why)) {
    problems.AddError("", 0, "the skin cannot be drawn: " + why);
    return problems;
  }
  std::string error;
  skin_program_ = internal::CompileProgram(kSkinVertex, kSkinFragment, &error);
  background_program_ = internal::CompileProgram(kBackgroundVertex, kBackgroundFragment, &error);
  line_program_ = internal::CompileProgram(kLineVertex, kLineFragment, &error);
  if (skin_program_ == 0 || background_program_ == 0 || line_program_ == 0) {
    problems.AddError("", 0, "the renderer's shaders do not build: " + error);
    return problems;
  }
  if (skin != nullptr) {
    problems.Append(InitSkin(model, *skin));
    if (problems.HasErrors()) return problems;
  }
  glGenVertexArrays(1, &background_vao_);

  parts_.resize(meshes.size());
  triangle_count_ = 0;
  std::vector<float> interleaved;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const Mesh& mesh = meshes[i];
    Part& part = parts_[i];
    part.index_count = static_cast<int>(mesh.indices.size());
    if (part.index_count == 0) continue;
    triangle_count_ += mesh.triangle_count();
    interleaved.clear();
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      const Vec3& p = mesh.positions[v];
      const Vec3& n = mesh.normals[v];
      interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    UploadBuffers(&part.vao, &part.vbo, &part.ibo, interleaved.data(),
                  interleaved.size() * sizeof(float), mesh.indices);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
  }
  tints_.assign(meshes.size(), glm::vec4(0));
  parents_.clear();
  lengths_.clear();
  for (const HandNode& node : model.nodes()) {
    parents_.push_back(node.parent);
    lengths_.push_back(node.length);
  }
  overlay_vertices_.assign(meshes.size() * kOverlayVerticesPerNode * kFloatsPerOverlayVertex, 0);
  glGenVertexArrays(1, &overlay_vao_);
  glGenBuffers(1, &overlay_vbo_);
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  glBufferData(GL_ARRAY_BUFFER, overlay_vertices_.size() * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kFloatsPerOverlayVertex * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kFloatsPerOverlayVertex * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  return problems;
}

Problems HandRenderer::InitSkin(const HandModel& model, const Skin& skin) {
  Problems problems;
  std::string error;
  skinned_program_ = internal::CompileProgram(kSkinnedVertex, kSkinFragment, &error);
  if (skinned_program_ == 0) {
    problems.AddError("", 0, "the renderer's skinning shader does not build: " + error);
    return problems;
  }
  rest_nodes_.resize(model.node_count());
  if (!ComputeForwardKinematics(model, Phase{}, rest_nodes_.data(), model.node_count())) {
    problems.AddError("", 0, "the hand model's rest pose cannot be posed");
    return problems;
  }
  skinned_ = true;
  u_real_ = glGetUniformLocation(skinned_program_, "u_real");
  u_dual_ = glGetUniformLocation(skinned_program_, "u_dual");
  u_joint_tint_ = glGetUniformLocation(skinned_program_, "u_joint_tint");
  skin_joints_.joints = skin.joints;
  u_amount_ = glGetUniformLocation(skinned_program_, "u_amount");
  // The corrective shapes' drivers (their offsets go to the GPU below).
  skin_joints_.correctives.clear();
  for (const SkinCorrective& c : skin.correctives) {
    skin_joints_.correctives.push_back({c.name, c.node, c.parent, c.axis, c.from, c.to, {}, {}});
  }
  tint_nodes_ = TintNodes(skin);
  joint_transforms_.assign(skin.joint_count(), Transform{});
  joint_real_.assign(skin.joint_count(), glm::vec4(0));
  joint_dual_.assign(skin.joint_count(), glm::vec4(0));
  joint_tints_.assign(skin.joint_count(), glm::vec4(0));

  std::vector<SkinVertex> vertices(skin.vertex_count());
  for (int v = 0; v < skin.vertex_count(); ++v) {
    SkinVertex& out = vertices[v];
    const Vec3& p = skin.mesh.positions[v];
    const Vec3& n = skin.mesh.normals[v];
    out.position[0] = p.x, out.position[1] = p.y, out.position[2] = p.z;
    out.normal[0] = n.x, out.normal[1] = n.y, out.normal[2] = n.z;
    if (skin.colors.empty()) {
      for (int c = 0; c < 3; ++c) out.albedo[c] = kSkinTone[c];
    } else {
      const Vec3& a = skin.colors[v];
      out.albedo[0] = a.x, out.albedo[1] = a.y, out.albedo[2] = a.z;
    }
    for (int k = 0; k < kMaxSkinInfluences; ++k) {
      out.weights[k] = skin.weights[v][k];
      out.joints[k] = skin.joint_indices[v][k];
    }
  }
  // The triangles that may fold first, drawn double-sided; the rest culled.
  const SkinFaceOrder faces = OrderSkinFaces(skin, model);
  skin_.index_count = static_cast<int>(faces.indices.size());
  skin_double_sided_indices_ = 3 * faces.double_sided_triangles;
  UploadBuffers(&skin_.vao, &skin_.vbo, &skin_.ibo, vertices.data(),
                vertices.size() * sizeof(SkinVertex), faces.indices);
  const auto offset = [](size_t bytes) { return reinterpret_cast<void*>(bytes); };
  constexpr GLsizei kStride = sizeof(SkinVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(SkinVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(SkinVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(SkinVertex, albedo)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(SkinVertex, weights)));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 4, GL_UNSIGNED_BYTE, kStride, offset(offsetof(SkinVertex, joints)));
  // The corrective shapes: a vertex's offsets, then its normal offsets, in
  // a buffer of their own.
  const int correctives = static_cast<int>(skin.correctives.size());
  if (correctives > 0) {
    std::vector<float> offsets;
    offsets.reserve(static_cast<size_t>(skin.vertex_count()) * correctives * 6);
    for (int v = 0; v < skin.vertex_count(); ++v) {
      for (const SkinCorrective& c : skin.correctives) {
        offsets.insert(offsets.end(), {c.offsets[v].x, c.offsets[v].y, c.offsets[v].z});
      }
      for (const SkinCorrective& c : skin.correctives) {
        const Vec3 d = c.normal_offsets[v];
        offsets.insert(offsets.end(), {d.x, d.y, d.z});
      }
    }
    glGenBuffers(1, &skin_corrective_vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, skin_corrective_vbo_);
    glBufferData(GL_ARRAY_BUFFER, offsets.size() * sizeof(float), offsets.data(), GL_STATIC_DRAW);
    const GLsizei stride = correctives * 6 * sizeof(float);
    for (int c = 0; c < correctives; ++c) {
      glEnableVertexAttribArray(5 + c);
      glVertexAttribPointer(5 + c, 3, GL_FLOAT, GL_FALSE, stride, offset(c * 3 * sizeof(float)));
      glEnableVertexAttribArray(9 + c);
      glVertexAttribPointer(9 + c, 3, GL_FLOAT, GL_FALSE, stride,
                            offset((correctives + c) * 3 * sizeof(float)));
    }
  }
  for (int c = correctives; c < kMaxSkinCorrectives; ++c) {
    glVertexAttrib3f(5 + c, 0, 0, 0);
    glVertexAttrib3f(9 + c, 0, 0, 0);
  }
  glBindVertexArray(0);
  return problems;
}

void HandRenderer::SetTint(int node, glm::vec4 rgba) {
  if (node >= 0 && node < static_cast<int>(tints_.size())) tints_[node] = rgba;
}

void HandRenderer::ClearTints() {
  for (glm::vec4& t : tints_) t = glm::vec4(0);
}

void HandRenderer::DrawBackground() {
  glDisable(GL_DEPTH_TEST);
  glUseProgram(background_program_);
  glBindVertexArray(background_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void HandRenderer::ClearInto(int x, int y, int width, int height) {
  glViewport(x, y, width, height);
  glScissor(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  DrawBackground();
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
}

void HandRenderer::DrawInto(const Transform* nodes, const Camera& camera, int x, int y, int width,
                            int height, const RenderOptions& options) {
  glViewport(x, y, width, height);
  glScissor(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_MULTISAMPLE);
  const bool ghost = options.opacity < 1;
  if (ghost) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
  } else if (options.background) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    DrawBackground();
  } else {
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  // Mirroring flips the winding of every triangle.
  glFrontFace(options.mirror ? GL_CW : GL_CCW);

  const glm::mat4 view = camera.ViewMatrix();
  const glm::mat4 view_projection =
      camera.ProjectionMatrix(float(width) / float(std::max(height, 1))) * view;
  const glm::mat4 mirror = glm::scale(glm::mat4(1), glm::vec3(options.mirror ? -1 : 1, 1, 1));
  // Key light from the camera's upper left, fill from its right.
  const glm::mat3 camera_to_world = glm::transpose(glm::mat3(view));
  const glm::vec3 key = glm::normalize(camera_to_world * glm::vec3(-0.5f, 0.7f, 0.6f));
  const glm::vec3 fill = glm::normalize(camera_to_world * glm::vec3(0.8f, -0.2f, 0.5f));
  const glm::vec3 eye = camera.Eye();

  if (skinned_ && !options.segments) {
    SetShading(skinned_program_, view_projection, eye, key, fill, options.opacity);
    // A ghost culls every back face: one layer.
    DrawSkin(nodes, mirror, ghost ? SkinCulling::kAll : options.skin_culling);
    glEnable(GL_CULL_FACE);
  } else {
    SetShading(skin_program_, view_projection, eye, key, fill, options.opacity);
    DrawSegments(nodes, mirror);
  }
  glFrontFace(GL_CCW);
  if (options.skeleton || options.joint_axes) {
    DrawOverlay(nodes, view_projection * mirror, options);
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  if (ghost) {
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }
}

void HandRenderer::SetShading(unsigned program, const glm::mat4& view_projection,
                              const glm::vec3& eye, const glm::vec3& key, const glm::vec3& fill,
                              float opacity) {
  glUseProgram(program);
  glUniformMatrix4fv(glGetUniformLocation(program, "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glUniform3fv(glGetUniformLocation(program, "u_eye"), 1, glm::value_ptr(eye));
  glUniform1f(glGetUniformLocation(program, "u_opacity"), opacity);
  glUniform3fv(glGetUniformLocation(program, "u_key_direction"), 1, glm::value_ptr(key));
  glUniform3fv(glGetUniformLocation(program, "u_fill_direction"), 1, glm::value_ptr(fill));
}

void HandRenderer::DrawSegments(const Transform* nodes, const glm::mat4& mirror) {
  const GLint u_model = glGetUniformLocation(skin_program_, "u_model");
  const GLint u_normal = glGetUniformLocation(skin_program_, "u_normal_matrix");
  const GLint u_tint = glGetUniformLocation(skin_program_, "u_tint");
  glUniform3fv(glGetUniformLocation(skin_program_, "u_albedo"), 1, kSkinTone);
  for (size_t i = 0; i < parts_.size(); ++i) {
    const Part& part = parts_[i];
    if (part.index_count == 0) continue;
    const glm::mat4 model = mirror * ToMat4(nodes[i]);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
    glUniformMatrix4fv(u_model, 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix3fv(u_normal, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    glUniform4fv(u_tint, 1, glm::value_ptr(tints_[i]));
    glBindVertexArray(part.vao);
    glDrawElements(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT, nullptr);
  }
}

void HandRenderer::DrawSkin(const Transform* nodes, const glm::mat4& mirror, SkinCulling culling) {
  PoseSkinJoints(skin_joints_, rest_nodes_.data(), nodes, joint_transforms_.data());
  const int n = skin_joints_.joint_count();
  for (int j = 0; j < n; ++j) {
    const DualQuaternion dq = ToDualQuaternion(joint_transforms_[j]);
    joint_real_[j] = ShaderQuat(dq.real);
    joint_dual_[j] = ShaderQuat(dq.dual);
    const int node = tint_nodes_[j];
    const glm::vec4 tint = node >= 0 ? tints_[node] : glm::vec4(0);
    joint_tints_[j] = glm::vec4(glm::vec3(tint) * tint.a, tint.a);
  }
  glUniform4fv(u_real_, n, glm::value_ptr(joint_real_[0]));
  glUniform4fv(u_dual_, n, glm::value_ptr(joint_dual_[0]));
  glUniform4fv(u_joint_tint_, n, glm::value_ptr(joint_tints_[0]));
  float amounts[kMaxSkinCorrectives] = {};
  CorrectiveAmounts(skin_joints_, rest_nodes_.data(), nodes, amounts);
  glUniform1fv(u_amount_, kMaxSkinCorrectives, amounts);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(mirror)));
  glUniformMatrix4fv(glGetUniformLocation(skinned_program_, "u_model"), 1, GL_FALSE,
                     glm::value_ptr(mirror));
  glUniformMatrix3fv(glGetUniformLocation(skinned_program_, "u_normal_matrix"), 1, GL_FALSE,
                     glm::value_ptr(normal_matrix));
  if (skin_.index_count == 0) return;
  glBindVertexArray(skin_.vao);
  // Where bent joints fold the skin, its triangles turn their backs: drawn
  // (shaded by their vertices' normals, or those turned toward the eye
  // when they face away) they close the fold instead of leaving a hole.
  // Elsewhere the closed skin shows only front faces.
  const int double_sided = culling == SkinCulling::kNone  ? skin_.index_count
                           : culling == SkinCulling::kAll ? 0
                                                          : skin_double_sided_indices_;
  if (double_sided > 0) {
    glDisable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, double_sided, GL_UNSIGNED_INT, nullptr);
  }
  if (double_sided < skin_.index_count) {
    glEnable(GL_CULL_FACE);
    glDrawElements(GL_TRIANGLES, skin_.index_count - double_sided, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(double_sided * sizeof(uint32_t)));
  }
}

void HandRenderer::DrawOverlay(const Transform* nodes, const glm::mat4& view_projection,
                               const RenderOptions& options) {
  float* out = overlay_vertices_.data();
  const glm::vec3 bone_color(0.10f, 0.22f, 0.55f);
  const glm::vec3 joint_color(0.95f, 0.80f, 0.10f);
  const int n = static_cast<int>(parts_.size());
  for (int i = 0; i < n; ++i) {
    const Transform& t = nodes[i];
    const glm::vec3 origin(t.t.x, t.t.y, t.t.z);
    const glm::vec3 y_axis(t.y.x, t.y.y, t.y.z);
    float* v = out + i * kOverlayVerticesPerNode * kFloatsPerOverlayVertex;
    PutVertex(v, origin, bone_color);
    PutVertex(v + 6, origin + y_axis * lengths_[i], bone_color);
    PutVertex(v + 12, origin, joint_color);
    const glm::vec3 axes[3] = {{t.x.x, t.x.y, t.x.z}, y_axis, {t.z.x, t.z.y, t.z.z}};
    for (int a = 0; a < 3; ++a) {
      glm::vec3 color(0);
      color[a] = 0.9f;
      PutVertex(v + 18 + a * 12, origin, color);
      PutVertex(v + 24 + a * 12, origin + axes[a] * kAxisLength, color);
    }
  }
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(line_program_);
  glUniformMatrix4fv(glGetUniformLocation(line_program_, "u_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(view_projection));
  glBindVertexArray(overlay_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, overlay_vertices_.size() * sizeof(float),
                  overlay_vertices_.data());
  for (int i = 0; i < n; ++i) {
    const int first = i * kOverlayVerticesPerNode;
    if (options.skeleton) {
      glDrawArrays(GL_LINES, first, 2);
      glDrawArrays(GL_POINTS, first + 2, 1);
    }
    if (options.joint_axes) glDrawArrays(GL_LINES, first + 3, 6);
  }
  glEnable(GL_DEPTH_TEST);
}

}  // namespace dactyl::gl
