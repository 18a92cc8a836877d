// SPDX-License-Identifier: MIT
// BuildSkinnedGltf: the hand as one skinned mesh and an armature
// (dactyl/export/gltf_export.h), built with gltf::SkinnedRig.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_export.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "export/gltf_builder.h"
#include "export/gltf_skinned_rig.h"

namespace dactyl {
namespace {

using nlohmann::json;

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

// Joint j's placement local to its parent joint's (the root joint's parent
// is the root node, at the origin).
Transform LocalToParent(const Skin& skin, const std::vector<Transform>& placed, int j) {
  const int parent = skin.joints[j].parent;
  return parent < 0 ? placed[j] : gltf::Local(placed[parent], placed[j]);
}

}  // namespace

namespace gltf {

SkinnedRig::SkinnedRig(const HandModel& model, const Skin& skin, const GltfOptions& options)
    : model_(model),
      skin_(skin),
      options_(options),
      gltf_(NewAsset(!skin.colors.empty())),
      buffer_(&gltf_) {
  const int joints = skin.joint_count();
  const int vertices = skin.vertex_count();
  const bool left = options.left;
  auto mirror_vec = [&](Vec3 v) { return left ? Vec3{-v.x, v.y, v.z} : v; };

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
  Bounds(positions.data(), vertices, 3, &lo, &hi);
  json attributes;
  attributes["POSITION"] =
      buffer_.Add(positions.data(), vertices, 3, "VEC3", kFloat, kArrayBuffer, &lo, &hi);
  attributes["NORMAL"] = buffer_.Add(normals.data(), vertices, 3, "VEC3", kFloat, kArrayBuffer);
  if (!colors.empty()) {
    attributes["COLOR_0"] = buffer_.Add(colors.data(), vertices, 3, "VEC3", kFloat, kArrayBuffer);
  }
  // The skin's joint indices are bytes (at most kMaxSkinJoints joints).
  attributes["JOINTS_0"] =
      buffer_.Add(joint_indices.data(), vertices, 4, "VEC4", kUnsignedByte, kArrayBuffer);
  attributes["WEIGHTS_0"] = buffer_.Add(weights.data(), vertices, 4, "VEC4", kFloat, kArrayBuffer);
  const int index_accessor =
      buffer_.Add(indices.data(), indices.size(), 1, "SCALAR", kUnsignedInt, kElementArrayBuffer);
  json primitive = {{"attributes", attributes}, {"indices", index_accessor}, {"material", 0}};
  json skin_mesh = {{"name", "skin"}};
  // The corrective shapes as morph targets (their weights animated with the
  // joints), their drivers in the extras for our own reader.
  if (!skin.correctives.empty()) {
    json targets = json::array(), names = json::array(), drivers = json::array();
    for (const SkinCorrective& c : skin.correctives) {
      std::vector<float> offsets, normal_offsets;
      offsets.reserve(3 * vertices);
      normal_offsets.reserve(3 * vertices);
      for (int v = 0; v < vertices; ++v) {
        const Vec3 o = mirror_vec(c.offsets[v]), d = mirror_vec(c.normal_offsets[v]);
        offsets.insert(offsets.end(), {o.x, o.y, o.z});
        normal_offsets.insert(normal_offsets.end(), {d.x, d.y, d.z});
      }
      std::vector<float> olo, ohi;
      Bounds(offsets.data(), vertices, 3, &olo, &ohi);
      targets.push_back({{"POSITION", buffer_.Add(offsets.data(), vertices, 3, "VEC3", kFloat,
                                                  kArrayBuffer, &olo, &ohi)},
                         {"NORMAL", buffer_.Add(normal_offsets.data(), vertices, 3, "VEC3", kFloat,
                                                kArrayBuffer)}});
      names.push_back(c.name);
      drivers.push_back({{"name", c.name},
                         {"node", model.nodes()[c.node].name},
                         {"axis", {c.axis.x, c.axis.y, c.axis.z}},
                         {"from", c.from},
                         {"to", c.to}});
    }
    primitive["targets"] = targets;
    skin_mesh["weights"] = std::vector<float>(skin.correctives.size(), 0.f);
    skin_mesh["extras"] = {{"targetNames", names}, {"dactyl_correctives", drivers}};
  }
  skin_mesh["primitives"] = json::array({primitive});
  gltf_["meshes"] = json::array({skin_mesh});

  // The joints in the bind pose: their nodes' rest transforms and the
  // inverse bind matrices.
  std::vector<Transform> bind(joints);
  for (int j = 0; j < joints; ++j)
    bind[j] = left ? MirroredX(skin.joints[j].bind) : skin.joints[j].bind;
  std::vector<float> inverse_binds;
  for (int j = 0; j < joints; ++j) AppendMatrix(Inverse(bind[j]), &inverse_binds);
  const int ibm = buffer_.Add(inverse_binds.data(), joints, 16, "MAT4", kFloat, 0);

  // Node 0 the root, 1 + j joint j, then the mesh's node.
  const int mesh_node = joints + 1;
  gltf_["nodes"] = json::array({{{"name", options.name}}});
  bind_rotation_.resize(joints);
  bind_translation_.resize(joints);
  for (int j = 0; j < joints; ++j) {
    const Transform local = LocalToParent(skin, bind, j);
    const Quat q = ToQuat(local);
    bind_rotation_[j] = q;
    bind_translation_[j] = local.t;
    gltf_["nodes"].push_back({{"name", skin.joints[j].name},
                              {"rotation", {q.x, q.y, q.z, q.w}},
                              {"translation", {local.t.x, local.t.y, local.t.z}}});
    const int parent = skin.joints[j].parent;
    gltf_["nodes"][parent < 0 ? 0 : parent + 1]["children"].push_back(j + 1);
  }
  gltf_["nodes"].push_back({{"name", options.name + " skin"}, {"mesh", 0}, {"skin", 0}});
  json joint_nodes = json::array();
  for (int j = 0; j < joints; ++j) joint_nodes.push_back(j + 1);
  gltf_["skins"] = json::array({{{"name", options.name},
                                 {"inverseBindMatrices", ibm},
                                 {"skeleton", 0},
                                 {"joints", joint_nodes}}});
  gltf_["scenes"] = json::array({{{"name", options.name}, {"nodes", {0, mesh_node}}}});

  rest_.resize(model.node_count());
  ComputeForwardKinematics(model, Phase{}, rest_.data(), model.node_count());
}

bool SkinnedRig::Sample(const Timeline& timeline, float from, float to, SkinnedClip* clip,
                        const ProgressHook& progress) const {
  const int n = model_.node_count();
  const int joints = skin_.joint_count();
  clip->times = SampleTimes(to - from, options_.fps);
  const int64_t samples = static_cast<int64_t>(clip->times.size());
  clip->rotations.assign(joints, {});
  clip->translations.assign(joints, {});
  for (int j = 0; j < joints; ++j) {
    clip->rotations[j].reserve(4 * samples);
    clip->translations[j].reserve(3 * samples);
  }
  const size_t correctives = skin_.correctives.size();
  clip->corrective_amounts.clear();
  clip->corrective_amounts.reserve(correctives * samples);
  float amounts[kMaxSkinCorrectives] = {};
  std::vector<Transform> now(n), transforms(joints), placed(joints);
  Phase pose;
  TimelineSampler sampler(timeline);
  for (int64_t s = 0; s < samples; ++s) {
    // The last sample at `to` itself, not `from` plus the clip's length.
    sampler.Sample(s + 1 == samples ? to : from + clip->times[s], &pose);
    ComputeForwardKinematics(model_, pose, now.data(), n);
    PoseSkinJoints(skin_, rest_.data(), now.data(), transforms.data());
    CorrectiveAmounts(skin_, rest_.data(), now.data(), amounts);
    clip->corrective_amounts.insert(clip->corrective_amounts.end(), amounts, amounts + correctives);
    for (int j = 0; j < joints; ++j) {
      placed[j] = transforms[j] * skin_.joints[j].bind;
      if (options_.left) placed[j] = MirroredX(placed[j]);
    }
    for (int j = 0; j < joints; ++j) {
      const Transform local = LocalToParent(skin_, placed, j);
      AppendRotation(ToQuat(local), &clip->rotations[j]);
      clip->translations[j].insert(clip->translations[j].end(), {local.t.x, local.t.y, local.t.z});
    }
    // Told every 256 samples and at the end: a text's sampling is long
    // only when it has many.
    if ((s % 256 == 255 || s + 1 == samples) && !ReportProgress(progress, s + 1, samples)) {
      return false;
    }
  }
  return true;
}

void SkinnedRig::AddAnimations(const std::vector<SkinnedClip>& clips) {
  const int joints = skin_.joint_count();
  // A channel for what leaves the bind pose in some clip (a micrometre of
  // translation is float rounding, not motion).
  std::vector<bool> turns(joints, false), moves(joints, false);
  for (int j = 0; j < joints; ++j) {
    const Quat& q = bind_rotation_[j];
    const float rotation[4] = {q.x, q.y, q.z, q.w};
    const Vec3& t = bind_translation_[j];
    const float translation[3] = {t.x, t.y, t.z};
    for (const SkinnedClip& clip : clips) {
      turns[j] = turns[j] || DiffersFrom(clip.rotations[j], rotation, 4, 1e-7f);
      moves[j] = moves[j] || DiffersFrom(clip.translations[j], translation, 3, 1e-6f);
    }
  }
  if (std::find(turns.begin(), turns.end(), true) == turns.end() &&
      std::find(moves.begin(), moves.end(), true) == moves.end()) {
    return;
  }
  for (const SkinnedClip& clip : clips) {
    const size_t samples = clip.times.size();
    json animation = {
        {"name", clip.name}, {"channels", json::array()}, {"samplers", json::array()}};
    const std::vector<float> tmin{clip.times.front()}, tmax{clip.times.back()};
    const int input = buffer_.Add(clip.times.data(), samples, 1, "SCALAR", kFloat, 0, &tmin, &tmax);
    auto add_channel = [&](int node, const char* path, const std::vector<float>& values,
                           int components, const char* type) {
      const int output = buffer_.Add(values.data(), samples, components, type, kFloat, 0);
      animation["samplers"].push_back(
          {{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                       {"target", {{"node", node}, {"path", path}}}});
    };
    for (int j = 0; j < joints; ++j) {
      if (turns[j]) add_channel(j + 1, "rotation", clip.rotations[j], 4, "VEC4");
      if (moves[j]) add_channel(j + 1, "translation", clip.translations[j], 3, "VEC3");
    }
    if (!skin_.correctives.empty()) {  // The mesh's node: the morph targets' weights.
      const int output = buffer_.Add(clip.corrective_amounts.data(), clip.corrective_amounts.size(),
                                     1, "SCALAR", kFloat, 0);
      animation["samplers"].push_back(
          {{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
      animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                       {"target", {{"node", joints + 1}, {"path", "weights"}}}});
    }
    animation["extras"] = clip.extras;
    gltf_["animations"].push_back(animation);
    samples_ += static_cast<int>(samples);
    duration_ += clip.times.back();
    ++animations_;
  }
}

GltfAsset SkinnedRig::Finish() {
  GltfAsset asset;
  asset.bin = buffer_.Take();
  gltf_["buffers"] = json::array({{{"byteLength", asset.bin.size()}}});
  asset.json = gltf::Serialize(gltf_);
  asset.nodes = skin_.joint_count() + 2;
  asset.joints = skin_.joint_count();
  asset.samples = samples_;
  asset.duration = duration_;
  asset.animations = animations_;
  return asset;
}

}  // namespace gltf

GltfAsset BuildSkinnedGltf(const HandModel& model, const Skin& skin, const Timeline& timeline,
                           const std::string& text, const GltfOptions& options) {
  gltf::SkinnedRig rig(model, skin, options);
  if (timeline.Duration() > 0) {
    gltf::SkinnedClip clip;
    clip.name = "spelling";
    if (!rig.Sample(timeline, 0, timeline.Duration(), &clip, options.progress)) return {};
    clip.extras = gltf::SpellingExtras(timeline, text, options.left);
    rig.AddAnimations({clip});
  }
  return rig.Finish();
}

}  // namespace dactyl
