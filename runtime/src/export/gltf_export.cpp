// SPDX-License-Identifier: MIT
#include "dactyl/export/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "dactyl/io/file_util.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "export/gltf_builder.h"

namespace dactyl {

using gltf::AppendRotation;
using gltf::Bounds;
using gltf::BufferBuilder;
using gltf::kArrayBuffer;
using gltf::kElementArrayBuffer;
using gltf::kFloat;
using gltf::kUnsignedInt;
using gltf::Quat;
using gltf::SampleTimes;
using gltf::ToQuat;
using gltf::Varies;
using nlohmann::json;

GltfAsset BuildGltf(const HandModel& model, const std::vector<Mesh>& meshes,
                    const Timeline& timeline, const std::string& text, const GltfOptions& options) {
  const int n = model.node_count();
  const float mirror = options.left ? -1.f : 1.f;
  // x -> -x: positions and normals flip x, triangles their winding; a
  // rotation quaternion (x, y, z, w) becomes (x, -y, -z, w).
  auto mirror_vec = [&](Vec3 v) { return Vec3{v.x * mirror, v.y, v.z}; };
  auto mirror_quat = [&](Quat q) { return options.left ? gltf::MirrorQuat(q) : q; };

  json gltf = gltf::NewAsset();
  BufferBuilder buffer(&gltf);

  // Meshes, one a node that has one.
  gltf["meshes"] = json::array();
  std::vector<int> mesh_of(n, -1);
  for (int i = 0; i < n && i < static_cast<int>(meshes.size()); ++i) {
    const Mesh& mesh = meshes[i];
    if (mesh.positions.empty() || mesh.indices.empty()) continue;
    std::vector<float> positions, normals;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      const Vec3 p = mirror_vec(mesh.positions[v]);
      const Vec3 nn = mirror_vec(mesh.normals[v]);
      const float len = std::sqrt(Dot(nn, nn));
      positions.insert(positions.end(), {p.x, p.y, p.z});
      normals.insert(normals.end(), {nn.x / len, nn.y / len, nn.z / len});
    }
    std::vector<uint32_t> indices = mesh.indices;
    if (options.left) {
      for (size_t t = 0; t + 2 < indices.size(); t += 3) std::swap(indices[t + 1], indices[t + 2]);
    }
    std::vector<float> lo, hi;
    Bounds(positions.data(), mesh.positions.size(), 3, &lo, &hi);
    const int pos = buffer.Add(positions.data(), mesh.positions.size(), 3, "VEC3", kFloat,
                               kArrayBuffer, &lo, &hi);
    const int nor =
        buffer.Add(normals.data(), mesh.normals.size(), 3, "VEC3", kFloat, kArrayBuffer);
    const int idx =
        buffer.Add(indices.data(), indices.size(), 1, "SCALAR", kUnsignedInt, kElementArrayBuffer);
    mesh_of[i] = static_cast<int>(gltf["meshes"].size());
    gltf["meshes"].push_back({{"name", model.nodes()[i].name},
                              {"primitives",
                               {{{"attributes", {{"POSITION", pos}, {"NORMAL", nor}}},
                                 {"indices", idx},
                                 {"material", 0}}}}});
  }

  // Every node's local transform at every sample.
  const std::vector<float> times = SampleTimes(timeline.Duration(), options.fps);
  const size_t samples = times.size();
  std::vector<std::vector<float>> rotations(n), translations(n);
  std::vector<Transform> world(n);
  Phase pose;
  TimelineSampler sampler(timeline);
  for (size_t s = 0; s < samples; ++s) {
    sampler.Sample(times[s], &pose);
    ComputeForwardKinematics(model, pose, world.data(), n);
    for (int i = 0; i < n; ++i) {
      const int parent = model.nodes()[i].parent;
      const Transform local = parent < 0 ? world[i] : gltf::Local(world[parent], world[i]);
      AppendRotation(mirror_quat(ToQuat(local)), &rotations[i]);
      const Vec3 tr = mirror_vec(local.t);
      translations[i].insert(translations[i].end(), {tr.x, tr.y, tr.z});
    }
    if ((s % 256 == 255 || s + 1 == samples) &&
        !ReportProgress(options.progress, static_cast<int64_t>(s + 1),
                        static_cast<int64_t>(samples))) {
      return {};
    }
  }

  // Nodes: the first sample's pose, children listed under their parents.
  gltf["nodes"] = json::array();
  for (int i = 0; i < n; ++i) {
    json node = {{"name", model.nodes()[i].name},
                 {"rotation", {rotations[i][0], rotations[i][1], rotations[i][2], rotations[i][3]}},
                 {"translation", {translations[i][0], translations[i][1], translations[i][2]}}};
    if (mesh_of[i] >= 0) node["mesh"] = mesh_of[i];
    gltf["nodes"].push_back(node);
  }
  std::vector<int> roots;
  for (int i = 0; i < n; ++i) {
    const int parent = model.nodes()[i].parent;
    if (parent < 0) {
      roots.push_back(i);
    } else {
      gltf["nodes"][parent]["children"].push_back(i);
    }
  }
  gltf["scenes"] = json::array({{{"name", options.name}, {"nodes", roots}}});

  // The animation: a sampler a channel, sharing the time accessor.
  json animation = {{"name", "spelling"}, {"channels", json::array()}, {"samplers", json::array()}};
  const std::vector<float> tmin{times.front()}, tmax{times.back()};
  const int input = buffer.Add(times.data(), samples, 1, "SCALAR", kFloat, 0, &tmin, &tmax);
  auto add_channel = [&](int node, const char* path, const std::vector<float>& values,
                         int components, const char* type) {
    const int output = buffer.Add(values.data(), samples, components, type, kFloat, 0);
    animation["samplers"].push_back(
        {{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
    animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1},
                                     {"target", {{"node", node}, {"path", path}}}});
  };
  // Only what moves gets a channel.
  for (int i = 0; i < n; ++i) {
    if (Varies(rotations[i], 4)) add_channel(i, "rotation", rotations[i], 4, "VEC4");
    if (Varies(translations[i], 3)) add_channel(i, "translation", translations[i], 3, "VEC3");
  }
  animation["extras"] = gltf::SpellingExtras(timeline, text, options.left);
  GltfAsset asset;
  if (!animation["channels"].empty()) {
    gltf["animations"] = json::array({animation});
    asset.animations = 1;
  }
  asset.bin = buffer.Take();
  gltf["buffers"] = json::array({{{"byteLength", asset.bin.size()}}});
  asset.json = gltf::Serialize(gltf);
  asset.nodes = n;
  asset.samples = static_cast<int>(samples);
  asset.duration = times.back();
  return asset;
}

uint64_t GlbLength(uint64_t json_bytes, uint64_t bin_bytes) {
  constexpr uint64_t kMax = UINT32_MAX;
  if (json_bytes > kMax || bin_bytes > kMax) return 0;  // No overflow below.
  const uint64_t total = 12 + 8 + (json_bytes + 3) / 4 * 4 + 8 + bin_bytes;
  return total <= kMax ? total : 0;
}

std::string GltfBufferPath(const std::string& path) {
  // The buffer goes beside it, under the same name.
  return path.substr(0, path.find_last_of('.')) + ".bin";
}

Problems WriteGltf(const std::string& path, const GltfAsset& asset) {
  Problems problems;
  if (HasExtension(path, ".gltf")) {
    const std::string bin_path = GltfBufferPath(path);
    const size_t slash = bin_path.find_last_of('/');
    json gltf = json::parse(asset.json);
    gltf["buffers"][0]["uri"] = slash == std::string::npos ? bin_path : bin_path.substr(slash + 1);
    problems.Append(WriteFileAtomic(bin_path, std::string(asset.bin.begin(), asset.bin.end())));
    if (problems.HasErrors()) return problems;
    problems.Append(WriteFileAtomic(path, gltf.dump(1)));
    return problems;
  }
  if (!HasExtension(path, ".glb")) {
    problems.AddError(path, 0, "the file name must end in .glb or .gltf");
    return problems;
  }
  const uint64_t total = GlbLength(asset.json.size(), asset.bin.size());
  if (total == 0) {
    problems.AddError(path, 0,
                      "the asset is too large for a .glb (" +
                          std::to_string(asset.json.size() + asset.bin.size()) +
                          " bytes; the format's limit is 4294967295)");
    return problems;
  }
  std::string json_chunk = asset.json;
  while (json_chunk.size() % 4 != 0) json_chunk.push_back(' ');
  std::string out;
  auto put32 = [&](uint32_t v) {
    for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
  };
  put32(0x46546C67);  // "glTF"
  put32(2);
  put32(static_cast<uint32_t>(total));
  put32(static_cast<uint32_t>(json_chunk.size()));
  put32(0x4E4F534A);  // "JSON"
  out += json_chunk;
  put32(static_cast<uint32_t>(asset.bin.size()));
  put32(0x004E4942);  // "BIN"
  out.append(asset.bin.begin(), asset.bin.end());
  return WriteFileAtomic(path, out);
}

}  // namespace dactyl
