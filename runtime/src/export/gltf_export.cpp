// SPDX-License-Identifier: MIT
#include "dactyl/export/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "dactyl/io/file_util.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"

namespace dactyl {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

struct Quat {
  float x = 0, y = 0, z = 0, w = 1;
};

// The rotation of `t` as a unit quaternion (Shepperd's method).
Quat ToQuat(const Transform& t) {
  // Matrix entries m[row][column]; the columns are t.x, t.y, t.z.
  const float m00 = t.x.x, m10 = t.x.y, m20 = t.x.z;
  const float m01 = t.y.x, m11 = t.y.y, m21 = t.y.z;
  const float m02 = t.z.x, m12 = t.z.y, m22 = t.z.z;
  Quat q;
  const float trace = m00 + m11 + m22;
  if (trace > 0) {
    const float s = std::sqrt(trace + 1) * 2;
    q = {(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, s / 4};
  } else if (m00 > m11 && m00 > m22) {
    const float s = std::sqrt(1 + m00 - m11 - m22) * 2;
    q = {s / 4, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s};
  } else if (m11 > m22) {
    const float s = std::sqrt(1 + m11 - m00 - m22) * 2;
    q = {(m01 + m10) / s, s / 4, (m12 + m21) / s, (m02 - m20) / s};
  } else {
    const float s = std::sqrt(1 + m22 - m00 - m11) * 2;
    q = {(m02 + m20) / s, (m12 + m21) / s, s / 4, (m10 - m01) / s};
  }
  const float n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

// parent^-1 * child for rigid transforms.
Transform Local(const Transform& parent, const Transform& child) {
  auto inv_rotate = [&](Vec3 v) {
    return Vec3{Dot(parent.x, v), Dot(parent.y, v), Dot(parent.z, v)};
  };
  return {inv_rotate(child.x), inv_rotate(child.y), inv_rotate(child.z),
          inv_rotate(child.t - parent.t)};
}

// The binary buffer and the accessors into it, one bufferView each.
class BufferBuilder {
 public:
  explicit BufferBuilder(json* gltf) : gltf_(gltf) {}

  // Appends `count` elements of `type` ("VEC3", ...) with `components`
  // floats or uint32s each; returns the accessor index.
  template <typename T>
  int Add(const T* data, size_t count, int components, const char* type, int component_type,
          int target, const std::vector<float>* min = nullptr,
          const std::vector<float>* max = nullptr) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    const size_t offset = bin_.size();
    const size_t bytes = count * components * sizeof(T);
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target != 0) view["target"] = target;
    (*gltf_)["bufferViews"].push_back(view);
    json accessor = {{"bufferView", (*gltf_)["bufferViews"].size() - 1},
                     {"componentType", component_type},
                     {"count", count},
                     {"type", type}};
    if (min != nullptr) accessor["min"] = *min;
    if (max != nullptr) accessor["max"] = *max;
    (*gltf_)["accessors"].push_back(accessor);
    return static_cast<int>((*gltf_)["accessors"].size()) - 1;
  }

  std::vector<uint8_t> Take() {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    return std::move(bin_);
  }

 private:
  json* gltf_;
  std::vector<uint8_t> bin_;
};

// Per-component minimum and maximum of `count` vectors of `n` floats.
void Bounds(const float* data, size_t count, int n, std::vector<float>* lo,
            std::vector<float>* hi) {
  lo->assign(n, INFINITY);
  hi->assign(n, -INFINITY);
  for (size_t i = 0; i < count; ++i) {
    for (int c = 0; c < n; ++c) {
      (*lo)[c] = std::min((*lo)[c], data[i * n + c]);
      (*hi)[c] = std::max((*hi)[c], data[i * n + c]);
    }
  }
}

// The sample times: every 1/fps and the timeline's end.
std::vector<float> SampleTimes(float duration, float fps) {
  std::vector<float> times;
  const float step = 1 / std::max(fps, 1.f);
  for (int i = 0;; ++i) {
    const float t = i * step;
    if (t >= duration - step * 1e-3f) break;
    times.push_back(t);
  }
  times.push_back(duration);
  return times;
}

}  // namespace

GltfAsset BuildGltf(const HandModel& model, const std::vector<Mesh>& meshes,
                    const Timeline& timeline, const std::string& text, const GltfOptions& options) {
  const int n = model.node_count();
  const float mirror = options.left ? -1.f : 1.f;
  // x -> -x: positions and normals flip x, triangles their winding; a
  // rotation quaternion (x, y, z, w) becomes (x, -y, -z, w).
  auto mirror_vec = [&](Vec3 v) { return Vec3{v.x * mirror, v.y, v.z}; };
  auto mirror_quat = [&](Quat q) { return options.left ? Quat{q.x, -q.y, -q.z, q.w} : q; };

  json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "Dactyl (dactyl export)"}};
  gltf["scene"] = 0;
  gltf["bufferViews"] = json::array();
  gltf["accessors"] = json::array();
  gltf["materials"] = json::array({{{"name", "skin"},
                                    {"pbrMetallicRoughness",
                                     {{"baseColorFactor", {0.87, 0.64, 0.52, 1.0}},
                                      {"metallicFactor", 0.0},
                                      {"roughnessFactor", 0.55}}}}});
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
  for (float t : times) {
    sampler.Sample(t, &pose);
    ComputeForwardKinematics(model, pose, world.data(), n);
    for (int i = 0; i < n; ++i) {
      const int parent = model.nodes()[i].parent;
      const Transform local = parent < 0 ? world[i] : Local(world[parent], world[i]);
      Quat q = mirror_quat(ToQuat(local));
      // q and -q are the same rotation: keep the one nearest the last
      // sample, so that interpolation takes the short way.
      const std::vector<float>& r = rotations[i];
      if (!r.empty()) {
        const size_t k = r.size() - 4;
        if (q.x * r[k] + q.y * r[k + 1] + q.z * r[k + 2] + q.w * r[k + 3] < 0) {
          q = {-q.x, -q.y, -q.z, -q.w};
        }
      }
      const Vec3 tr = mirror_vec(local.t);
      rotations[i].insert(rotations[i].end(), {q.x, q.y, q.z, q.w});
      translations[i].insert(translations[i].end(), {tr.x, tr.y, tr.z});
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
  auto varies = [&](const std::vector<float>& v, int components) {
    for (size_t s = 1; s < samples; ++s) {
      for (int c = 0; c < components; ++c) {
        if (std::fabs(v[s * components + c] - v[c]) > 1e-7f) return true;
      }
    }
    return false;
  };
  for (int i = 0; i < n; ++i) {
    if (varies(rotations[i], 4)) add_channel(i, "rotation", rotations[i], 4, "VEC4");
    if (varies(translations[i], 3)) add_channel(i, "translation", translations[i], 3, "VEC3");
  }
  json letters = json::array();
  for (const TimelineLetter& l : timeline.letters) {
    const std::string piece = l.text_offset + l.text_length <= text.size()
                                  ? text.substr(l.text_offset, l.text_length)
                                  : std::string();
    letters.push_back({{"text", piece},
                       {"start", l.start},
                       {"hold_start", l.hold_start},
                       {"hold_end", l.hold_end},
                       {"end", l.end}});
  }
  animation["extras"] = {
      {"text", text}, {"letters", letters}, {"hand", options.left ? "left" : "right"}};
  if (!animation["channels"].empty()) gltf["animations"] = json::array({animation});

  GltfAsset asset;
  asset.bin = buffer.Take();
  gltf["buffers"] = json::array({{{"byteLength", asset.bin.size()}}});
  asset.json = gltf.dump();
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
  const size_t dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".gltf") {
    const std::string bin_path = GltfBufferPath(path);
    const size_t slash = bin_path.find_last_of('/');
    json gltf = json::parse(asset.json);
    gltf["buffers"][0]["uri"] = slash == std::string::npos ? bin_path : bin_path.substr(slash + 1);
    problems.Append(WriteFileAtomic(bin_path, std::string(asset.bin.begin(), asset.bin.end())));
    if (problems.HasErrors()) return problems;
    problems.Append(WriteFileAtomic(path, gltf.dump(1)));
    return problems;
  }
  if (ext != ".glb") {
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
