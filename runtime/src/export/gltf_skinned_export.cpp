// SPDX-License-Identifier: MIT
// BuildSkinnedGltf: the hand as one skinned mesh and an armature
// (dactyl/export/gltf_export.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_export.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "export/gltf_builder.h"

namespace dactyl {
namespace {

using nlohmann::json;

// S T S with S = diag(-1, 1, 1): the placement x -> -x, still a rotation
// (no negative scale).
Transform Mirrored(const Transform& t) {
  return {{t.x.x, -t.x.y, -t.x.z},
          {-t.y.x, t.y.y, t.y.z},
          {-t.z.x, t.z.y, t.z.z},
          {-t.t.x, t.t.y, t.t.z}};
}

// The column-major 4x4 matrix of `t`.
void AppendMatrix(const Transform& t, std::vector<float>* out) {
  out->insert(out->end(), {t.x.x, t.x.y, t.x.z, 0, t.y.x, t.y.y, t.y.z, 0, t.z.x, t.z.y, t.z.z, 0,
                           t.t.x, t.t.y, t.t.z, 1});
}

// True when some sample of `samples` (`n` floats each) is farther than
// `tolerance` from `value` in some component; a quaternion (n == 4) is also
// near `value` when it is near -value.
bool DiffersFrom(const std::vector<float>& samples, const float* value, int n, float tolerance) {
  for (size_t s = 0; s + n <= samples.size(); s += n) {
    bool near = true, near_negated = n == 4;
    for (int c = 0; c < n; ++c) {
      near = near && std::fabs(samples[s + c] - value[c]) <= tolerance;
      near_negated = near_negated && std::fabs(samples[s + c] + value[c]) <= tolerance;
    }
    if (!near && !near_negated) return true;
  }
  return false;
}

// A vertex's influences as glTF wants them: each joint once, the weights
// summing to 1 (in float), a slot of weight 0 naming joint 0.
void NormalizedInfluences(const std::array<uint8_t, kMaxSkinInfluences>& joints,
                          const std::array<float, kMaxSkinInfluences>& weights, uint8_t* out_joints,
                          float* out_weights) {
  uint8_t j[kMaxSkinInfluences] = {0, 0, 0, 0};
  double w[kMaxSkinInfluences] = {0, 0, 0, 0};
  int used = 0;
  double sum = 0;
  for (int k = 0; k < kMaxSkinInfluences; ++k) {
    if (!(weights[k] > 0)) continue;
    int slot = 0;
    while (slot < used && j[slot] != joints[k]) ++slot;
    if (slot == used) j[used++] = joints[k];
    w[slot] += weights[k];
    sum += weights[k];
  }
  if (used == 0) {  // Bound to nothing: to the first joint the vertex names.
    j[0] = joints[0];
    w[0] = sum = 1;
    used = 1;
  }
  float rest = 1;
  for (int k = 0; k < kMaxSkinInfluences; ++k) {
    out_joints[k] = k < used ? j[k] : 0;
    out_weights[k] = k < used - 1 ? static_cast<float>(w[k] / sum) : 0;
    rest -= out_weights[k];
  }
  out_weights[used - 1] = rest;
}

}  // namespace

GltfAsset BuildSkinnedGltf(const HandModel& model, const Skin& skin, const Timeline& timeline,
                           const std::string& text, const GltfOptions& options) {
  const int n = model.node_count();
  const int joints = skin.joint_count();
  const int vertices = skin.vertex_count();
  const bool left = options.left;
  auto mirror_vec = [&](Vec3 v) { return left ? Vec3{-v.x, v.y, v.z} : v; };
  auto mirror = [&](const Transform& t) { return left ? Mirrored(t) : t; };
  // A joint's placement local to its parent joint (the root joint's parent
  // is the root node, at the origin).
  auto local_of = [&](const std::vector<Transform>& placed, int j) {
    const int parent = skin.joints[j].parent;
    return parent < 0 ? placed[j] : gltf::Local(placed[parent], placed[j]);
  };

  json gltf = gltf::NewAsset(!skin.colors.empty());
  gltf::BufferBuilder buffer(&gltf);

  // The mesh, in the bind pose.
  std::vector<float> positions, normals, weights, colors;
  std::vector<uint8_t> joint_indices;
  positions.reserve(3 * vertices);
  normals.reserve(3 * vertices);
  weights.resize(4 * vertices);
  joint_indices.resize(4 * vertices);
  for (int v = 0; v < vertices; ++v) {
    const Vec3 p = mirror_vec(skin.mesh.positions[v]);
    const Vec3 nn = mirror_vec(skin.mesh.normals[v]);
    const float len = std::sqrt(Dot(nn, nn));
    positions.insert(positions.end(), {p.x, p.y, p.z});
    if (len > 0) {
      normals.insert(normals.end(), {nn.x / len, nn.y / len, nn.z / len});
    } else {
      normals.insert(normals.end(), {0, 1, 0});
    }
    NormalizedInfluences(skin.joint_indices[v], skin.weights[v], &joint_indices[4 * v],
                         &weights[4 * v]);
  }
  for (const Vec3& c : skin.colors) {
    colors.insert(colors.end(), {std::clamp(c.x, 0.f, 1.f), std::clamp(c.y, 0.f, 1.f),
                                 std::clamp(c.z, 0.f, 1.f)});
  }
  std::vector<uint32_t> indices = skin.mesh.indices;
  if (left) {  // Mirrored triangles keep facing out when their winding turns.
    for (size_t t = 0; t + 2 < indices.size(); t += 3) std::swap(indices[t + 1], indices[t + 2]);
  }
  std::vector<float> lo, hi;
  gltf::Bounds(positions.data(), vertices, 3, &lo, &hi);
  json attributes;
  attributes["POSITION"] =
      buffer.Add(positions.data(), vertices, 3, "VEC3", gltf::kFloat, gltf::kArrayBuffer, &lo, &hi);
  attributes["NORMAL"] =
      buffer.Add(normals.data(), vertices, 3, "VEC3", gltf::kFloat, gltf::kArrayBuffer);
  if (!colors.empty()) {
    attributes["COLOR_0"] =
        buffer.Add(colors.data(), vertices, 3, "VEC3", gltf::kFloat, gltf::kArrayBuffer);
  }
  // The skin's joint indices are bytes (at most kMaxSkinJoints joints).
  attributes["JOINTS_0"] = buffer.Add(joint_indices.data(), vertices, 4, "VEC4",
                                      gltf::kUnsignedByte, gltf::kArrayBuffer);
  attributes["WEIGHTS_0"] =
      buffer.Add(weights.data(), vertices, 4, "VEC4", gltf::kFloat, gltf::kArrayBuffer);
  const int index_accessor = buffer.Add(indices.data(), indices.size(), 1, "SCALAR",
                                        gltf::kUnsignedInt, gltf::kElementArrayBuffer);
  gltf["meshes"] = json::array(
      {{{"name", "skin"},
        {"primitives",
         {{{"attributes", attributes}, {"indices", index_accessor}, {"material", 0}}}}}});

  // The joints in the bind pose: their nodes' rest transforms and the
  // inverse bind matrices.
  std::vector<Transform> bind(joints);
  for (int j = 0; j < joints; ++j) bind[j] = mirror(skin.joints[j].bind);
  std::vector<float> inverse_binds;
  for (int j = 0; j < joints; ++j) AppendMatrix(Inverse(bind[j]), &inverse_binds);
  const int ibm = buffer.Add(inverse_binds.data(), joints, 16, "MAT4", gltf::kFloat, 0);

  // Node 0 the root, 1 + j joint j, then the mesh's node.
  const int mesh_node = joints + 1;
  gltf["nodes"] = json::array({{{"name", options.name}}});
  std::vector<gltf::Quat> bind_rotation(joints);
  std::vector<Vec3> bind_translation(joints);
  for (int j = 0; j < joints; ++j) {
    const Transform local = local_of(bind, j);
    const gltf::Quat q = gltf::ToQuat(local);
    bind_rotation[j] = q;
    bind_translation[j] = local.t;
    gltf["nodes"].push_back({{"name", skin.joints[j].name},
                             {"rotation", {q.x, q.y, q.z, q.w}},
                             {"translation", {local.t.x, local.t.y, local.t.z}}});
    const int parent = skin.joints[j].parent;
    gltf["nodes"][parent < 0 ? 0 : parent + 1]["children"].push_back(j + 1);
  }
  gltf["nodes"].push_back({{"name", options.name + " skin"}, {"mesh", 0}, {"skin", 0}});
  json joint_nodes = json::array();
  for (int j = 0; j < joints; ++j) joint_nodes.push_back(j + 1);
  gltf["skins"] = json::array({{{"name", options.name},
                                {"inverseBindMatrices", ibm},
                                {"skeleton", 0},
                                {"joints", joint_nodes}}});
  gltf["scenes"] = json::array({{{"name", options.name}, {"nodes", {0, mesh_node}}}});

  // The animation: every joint's local placement at every sample.
  GltfAsset asset;
  if (timeline.Duration() > 0) {
    const std::vector<float> times = gltf::SampleTimes(timeline.Duration(), options.fps);
    const size_t samples = times.size();
    std::vector<std::vector<float>> rotations(joints), translations(joints);
    std::vector<Transform> rest(n), now(n), transforms(joints), placed(joints);
    ComputeForwardKinematics(model, Phase{}, rest.data(), n);
    Phase pose;
    TimelineSampler sampler(timeline);
    for (float t : times) {
      sampler.Sample(t, &pose);
      ComputeForwardKinematics(model, pose, now.data(), n);
      PoseSkinJoints(skin, rest.data(), now.data(), transforms.data());
      for (int j = 0; j < joints; ++j) placed[j] = mirror(transforms[j] * skin.joints[j].bind);
      for (int j = 0; j < joints; ++j) {
        const Transform local = local_of(placed, j);
        gltf::AppendRotation(gltf::ToQuat(local), &rotations[j]);
        translations[j].insert(translations[j].end(), {local.t.x, local.t.y, local.t.z});
      }
    }
    json animation = {
        {"name", "spelling"}, {"channels", json::array()}, {"samplers", json::array()}};
    const std::vector<float> tmin{times.front()}, tmax{times.back()};
    const int input = buffer.Add(times.data(), samples, 1, "SCALAR", gltf::kFloat, 0, &tmin, &tmax);
    auto add_channel = [&](int node, const char* path, const std::vector<float>& values,
                           int components, const char* type) {
      const int output = buffer.Add(values.data(), samples, components, type, gltf::kFloat, 0);
      animation["samplers"].push_back(
          {{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                       {"target", {{"node", node}, {"path", path}}}});
    };
    // A channel for what leaves the bind pose (a micrometre of translation
    // is float rounding, not motion).
    for (int j = 0; j < joints; ++j) {
      const gltf::Quat& q = bind_rotation[j];
      const float rotation[4] = {q.x, q.y, q.z, q.w};
      const float translation[3] = {bind_translation[j].x, bind_translation[j].y,
                                    bind_translation[j].z};
      if (DiffersFrom(rotations[j], rotation, 4, 1e-7f)) {
        add_channel(j + 1, "rotation", rotations[j], 4, "VEC4");
      }
      if (DiffersFrom(translations[j], translation, 3, 1e-6f)) {
        add_channel(j + 1, "translation", translations[j], 3, "VEC3");
      }
    }
    animation["extras"] = gltf::SpellingExtras(timeline, text, left);
    if (!animation["channels"].empty()) gltf["animations"] = json::array({animation});
    asset.samples = static_cast<int>(samples);
    asset.duration = times.back();
  }

  asset.bin = buffer.Take();
  gltf["buffers"] = json::array({{{"byteLength", asset.bin.size()}}});
  asset.json = gltf.dump();
  asset.nodes = joints + 2;
  asset.joints = joints;
  return asset;
}

}  // namespace dactyl
