// SPDX-License-Identifier: MIT
#include "dactyl/io/gltf_skin_io.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dactyl/io/file_util.h"
#include "io/gltf_reader.h"
#include "io/json_util.h"

namespace dactyl {
namespace {

using internal::Gltf;
using internal::Kind;
using nlohmann::json;

constexpr size_t kMaxVertices = size_t(1) << 22;

// A 4x4 matrix, column-major as in glTF.
struct Mat4 {
  double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double& at(int row, int col) { return m[col * 4 + row]; }
  double at(int row, int col) const { return m[col * 4 + row]; }
};

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 c;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) {
      double s = 0;
      for (int i = 0; i < 4; ++i) s += a.at(r, i) * b.at(i, k);
      c.at(r, k) = s;
    }
  }
  return c;
}

// The inverse by Gauss-Jordan elimination; false when (nearly) singular.
bool Invert(const Mat4& in, Mat4* out) {
  double a[4][8];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      a[r][c] = in.at(r, c);
      a[r][c + 4] = r == c ? 1 : 0;
    }
  }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r) {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    }
    if (!(std::fabs(a[pivot][c]) > 1e-12)) return false;
    std::swap(a[c], a[pivot]);
    const double p = a[c][c];
    for (double& v : a[c]) v /= p;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
    }
  }
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out->at(r, c) = a[r][c + 4];
  }
  return true;
}

// The rigid part of an affine matrix: its columns made orthonormal (scale
// and shear removed). False when they are degenerate or mirrored.
bool Orthonormalise(const Mat4& m, Transform* out) {
  double x[3], y[3], z[3];
  for (int r = 0; r < 3; ++r) {
    x[r] = m.at(r, 0);
    y[r] = m.at(r, 1);
    z[r] = m.at(r, 2);
  }
  auto dot = [](const double* a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const double lx = std::sqrt(dot(x, x));
  if (!(lx > 1e-12)) return false;
  for (double& v : x) v /= lx;
  const double d = dot(x, y);
  for (int r = 0; r < 3; ++r) y[r] -= d * x[r];
  const double ly = std::sqrt(dot(y, y));
  if (!(ly > 1e-12)) return false;
  for (double& v : y) v /= ly;
  const double c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                       x[0] * y[1] - x[1] * y[0]};
  if (!(dot(c, z) > 0)) return false;  // Mirrored or flat.
  out->x = {float(x[0]), float(x[1]), float(x[2])};
  out->y = {float(y[0]), float(y[1]), float(y[2])};
  out->z = {float(c[0]), float(c[1]), float(c[2])};
  out->t = {float(m.at(0, 3)), float(m.at(1, 3)), float(m.at(2, 3))};
  return std::isfinite(out->t.x) && std::isfinite(out->t.y) && std::isfinite(out->t.z);
}

// A node's local matrix from `matrix` or translation/rotation/scale.
bool LocalMatrix(const Gltf& g, const json& node, uint64_t index, Mat4* out) {
  const std::string what = "node " + std::to_string(index);
  auto numbers = [&](const char* key, size_t n, double* v) {
    if (!node.contains(key)) return true;
    const json& a = node[key];
    if (!a.is_array() || a.size() != n)
      return g.Error(what + ": '" + key + "' needs " + std::to_string(n) + " numbers");
    for (size_t i = 0; i < n; ++i) {
      if (!internal::GetNumber(a[i], &v[i])) {
        return g.Error(what + ": '" + key + "' holds something that is not a finite number");
      }
    }
    return true;
  };
  if (node.contains("matrix")) return numbers("matrix", 16, out->m);
  double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
  if (!numbers("translation", 3, t) || !numbers("rotation", 4, q) || !numbers("scale", 3, s)) {
    return false;
  }
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(len > 1e-9)) return g.Error(what + ": 'rotation' is not a unit quaternion");
  const double x = q[0] / len, y = q[1] / len, z = q[2] / len, w = q[3] / len;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out->at(row, col) = r[row][col] * s[col];
    out->at(row, 3) = t[row];
  }
  return true;
}

struct Primitive {
  std::vector<double> positions, normals, indices;
  std::vector<double> colors;                        // COLOR_0 as RGB (its alpha dropped), or none.
  std::vector<std::vector<double>> joints, weights;  // One pair per JOINTS_n/WEIGHTS_n.
  uint64_t count = 0;
};

bool ReadPrimitive(Gltf& g, const json& p, const std::string& what, Primitive* out) {
  if (!p.is_object() || !p.contains("attributes") || !p["attributes"].is_object()) {
    return g.Error(what + " has no attributes");
  }
  uint64_t mode = 4;
  if (!internal::GetField(g, p, "mode", 4, what, &mode)) return false;
  if (mode != 4) {
    return g.Error(what + ": mode " + std::to_string(mode) +
                   " is not TRIANGLES (4); only triangles are read");
  }
  const json& attributes = p["attributes"];
  if (!attributes.contains("JOINTS_0") || !attributes.contains("WEIGHTS_0")) {
    return g.Error(what +
                   " has no JOINTS_0 and WEIGHTS_0: every vertex of a skin needs joints "
                   "and weights");
  }
  if (!attributes.contains("POSITION")) return g.Error(what + " has no POSITION");
  uint64_t index = 0, count = 0;
  auto attribute = [&](const std::string& name, const char* type, int comps, Kind kind,
                       std::vector<double>* values) {
    if (!internal::GetField(g, attributes, name.c_str(), std::nullopt, what, &index) ||
        !internal::ReadAccessor(g, index, type, comps, kind, name + " of " + what, values,
                                &count)) {
      return false;
    }
    if (count != out->count) {
      return g.Error(what + ": " + name + " has " + std::to_string(count) + " elements, POSITION " +
                     std::to_string(out->count));
    }
    return true;
  };
  if (!internal::GetField(g, attributes, "POSITION", std::nullopt, what, &index) ||
      !internal::ReadAccessor(g, index, "VEC3", 3, Kind::kFloats, "POSITION of " + what,
                              &out->positions, &out->count)) {
    return false;
  }
  if (attributes.contains("NORMAL") &&
      !attribute("NORMAL", "VEC3", 3, Kind::kFloats, &out->normals)) {
    return false;
  }
  if (attributes.contains("COLOR_0")) {
    // VEC3 or VEC4, floats or normalised bytes or shorts.
    if (!internal::GetField(g, attributes, "COLOR_0", std::nullopt, what, &index)) return false;
    const json* accessor = internal::Element(g, "accessors", index, "COLOR_0 of " + what);
    if (accessor == nullptr) return false;
    const bool rgba = accessor->contains("type") && (*accessor)["type"] == "VEC4";
    std::vector<double> values;
    if (!attribute("COLOR_0", rgba ? "VEC4" : "VEC3", rgba ? 4 : 3, Kind::kWeights, &values)) {
      return false;
    }
    const int stride = rgba ? 4 : 3;
    out->colors.reserve(out->count * 3);
    for (uint64_t v = 0; v < out->count; ++v) {
      for (int c = 0; c < 3; ++c) out->colors.push_back(values[v * stride + c]);
    }
  }
  for (int set = 0;; ++set) {
    const std::string j = "JOINTS_" + std::to_string(set), w = "WEIGHTS_" + std::to_string(set);
    if (!attributes.contains(j) || !attributes.contains(w)) break;
    out->joints.emplace_back();
    out->weights.emplace_back();
    if (!attribute(j, "VEC4", 4, Kind::kIndices, &out->joints.back()) ||
        !attribute(w, "VEC4", 4, Kind::kWeights, &out->weights.back())) {
      return false;
    }
  }
  if (p.contains("indices")) {
    uint64_t n = 0;
    if (!internal::GetField(g, p, "indices", std::nullopt, what, &index) ||
        !internal::ReadAccessor(g, index, "SCALAR", 1, Kind::kIndices, "indices of " + what,
                                &out->indices, &n)) {
      return false;
    }
  } else {
    out->indices.resize(out->count);
    for (uint64_t i = 0; i < out->count; ++i) out->indices[i] = double(i);
  }
  if (out->indices.size() % 3 != 0) {
    return g.Error(what + ": " + std::to_string(out->indices.size()) +
                   " indices, not a multiple of 3");
  }
  for (double i : out->indices) {
    if (i >= double(out->count)) {
      return g.Error(what + ": index " + std::to_string(uint64_t(i)) + " names vertex " +
                     std::to_string(uint64_t(i)) + " of " + std::to_string(out->count));
    }
  }
  return true;
}

// Appends a primitive's vertices, their four largest influences renormalised.
bool AppendPrimitive(const Gltf& g, const Primitive& p, int joint_count, const std::string& what,
                     Skin* skin) {
  const uint32_t base = uint32_t(skin->mesh.positions.size());
  // Colours for all the vertices or none: a primitive without them next to
  // one with them gets the skin tone.
  if (!p.colors.empty() && skin->colors.size() < base) skin->colors.resize(base, kSkinAlbedo);
  if (p.colors.empty() && !skin->colors.empty()) {
    skin->colors.resize(base + p.count, kSkinAlbedo);
  }
  for (uint64_t v = 0; v < p.count; ++v) {
    const double* pos = &p.positions[v * 3];
    skin->mesh.positions.push_back({float(pos[0]), float(pos[1]), float(pos[2])});
    Vec3 n{0, 0, 0};
    if (!p.normals.empty()) {
      const double* d = &p.normals[v * 3];
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (len > 1e-12) n = {float(d[0] / len), float(d[1] / len), float(d[2] / len)};
    }
    skin->mesh.normals.push_back(n);
    if (!p.colors.empty()) {
      const double* c = &p.colors[v * 3];
      skin->colors.push_back({float(c[0]), float(c[1]), float(c[2])});
    }
    std::vector<std::pair<float, int>> influences;  // (weight, joint)
    for (size_t set = 0; set < p.joints.size(); ++set) {
      for (int k = 0; k < 4; ++k) {
        const double w = p.weights[set][v * 4 + k];
        const double joint = p.joints[set][v * 4 + k];
        if (w < 0) {
          return g.Error(what + ": vertex " + std::to_string(v) + " has a negative weight");
        }
        if (w == 0) continue;
        if (joint >= joint_count) {
          return g.Error(what + ": vertex " + std::to_string(v) + " is bound to joint " +
                         std::to_string(uint64_t(joint)) + " of a skin with " +
                         std::to_string(joint_count));
        }
        const int j = int(joint);
        auto same = std::find_if(influences.begin(), influences.end(),
                                 [&](const auto& i) { return i.second == j; });
        if (same != influences.end()) {
          same->first += float(w);
        } else {
          influences.push_back({float(w), j});
        }
      }
    }
    std::sort(influences.begin(), influences.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    if (influences.size() > kMaxSkinInfluences) influences.resize(kMaxSkinInfluences);
    float sum = 0;
    for (const auto& i : influences) sum += i.first;
    if (!(sum > 0) || !std::isfinite(sum)) {
      return g.Error(what + ": vertex " + std::to_string(v) + " has no weight on any joint");
    }
    std::array<uint8_t, kMaxSkinInfluences> ji{};
    std::array<float, kMaxSkinInfluences> wi{};
    for (size_t k = 0; k < influences.size(); ++k) {
      ji[k] = uint8_t(influences[k].second);
      wi[k] = influences[k].first / sum;
    }
    skin->joint_indices.push_back(ji);
    skin->weights.push_back(wi);
  }
  for (double i : p.indices) skin->mesh.indices.push_back(base + uint32_t(i));
  return true;
}

// The corrective shapes of a skin we wrote (gltf_skinned_export.cpp): the
// one primitive's morph targets, driven as its mesh's
// extras.dactyl_correctives say. False after an error.
bool ReadCorrectives(Gltf& g, const json& mesh, const std::string& what, const HandModel& model,
                     Skin* skin) {
  const json& drivers = mesh["extras"]["dactyl_correctives"];
  const json& primitives = mesh["primitives"];
  if (!drivers.is_array() || drivers.size() > size_t(kMaxSkinCorrectives)) {
    return g.Error(what + ": extras.dactyl_correctives is not a list of at most " +
                   std::to_string(kMaxSkinCorrectives) + " corrective shapes");
  }
  if (primitives.size() != 1 || !primitives[0].contains("targets") ||
      !primitives[0]["targets"].is_array() || primitives[0]["targets"].size() != drivers.size()) {
    return g.Error(what + ": its corrective shapes need one primitive with one morph target each");
  }
  const size_t n = skin->mesh.positions.size();
  for (size_t c = 0; c < drivers.size(); ++c) {
    const json& d = drivers[c];
    const std::string name = "corrective shape " + std::to_string(c) + " of " + what;
    SkinCorrective k;
    double axis[3], from = 0, to = 0;
    if (!d.is_object() || !d.contains("node") || !d["node"].is_string() || !d.contains("axis") ||
        !d["axis"].is_array() || d["axis"].size() != 3 || !d.contains("from") ||
        !d.contains("to") || !internal::GetNumber(d["from"], &from) ||
        !internal::GetNumber(d["to"], &to) || !internal::GetNumber(d["axis"][0], &axis[0]) ||
        !internal::GetNumber(d["axis"][1], &axis[1]) ||
        !internal::GetNumber(d["axis"][2], &axis[2])) {
      return g.Error(name + " needs a \"node\", an \"axis\" of 3 numbers, \"from\" and \"to\"");
    }
    k.name = d.contains("name") && d["name"].is_string() ? d["name"].get<std::string>()
                                                         : "corrective " + std::to_string(c);
    k.node = model.FindNode(d["node"].get<std::string>());
    if (k.node < 0) {
      return g.Error(name + ": no node '" + d["node"].get<std::string>() + "' in the hand model");
    }
    k.parent = model.nodes()[k.node].parent;
    k.axis = {float(axis[0]), float(axis[1]), float(axis[2])};
    k.from = float(from);
    k.to = float(to);
    const json& target = primitives[0]["targets"][c];
    const std::pair<const char*, std::vector<Vec3>*> attributes[] = {{"POSITION", &k.offsets},
                                                                     {"NORMAL", &k.normal_offsets}};
    for (const auto& [attribute, out] : attributes) {
      uint64_t index = 0, count = 0;
      std::vector<double> values;
      if (!target.is_object() ||
          !internal::GetField(g, target, attribute, std::nullopt, name, &index) ||
          !internal::ReadAccessor(g, index, "VEC3", 3, Kind::kFloats,
                                  std::string(attribute) + " of " + name, &values, &count)) {
        return false;
      }
      if (count != n) {
        return g.Error(name + ": " + attribute + " has " + std::to_string(count) +
                       " elements, the mesh " + std::to_string(n));
      }
      out->reserve(n);
      for (size_t v = 0; v < n; ++v) {
        out->push_back({float(values[3 * v]), float(values[3 * v + 1]), float(values[3 * v + 2])});
      }
    }
    skin->correctives.push_back(std::move(k));
  }
  return true;
}

// Smooth normals (area-weighted) where the file gave none or a zero one.
void FillNormals(Mesh* mesh) {
  std::vector<Vec3> sum(mesh->positions.size());
  for (size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    const Vec3 a = mesh->positions[mesh->indices[t]], b = mesh->positions[mesh->indices[t + 1]],
               c = mesh->positions[mesh->indices[t + 2]];
    const Vec3 u = b - a, v = c - a;
    const Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    for (int k = 0; k < 3; ++k) sum[mesh->indices[t + k]] = sum[mesh->indices[t + k]] + n;
  }
  for (size_t v = 0; v < mesh->normals.size(); ++v) {
    Vec3& n = mesh->normals[v];
    if (Dot(n, n) > 0) continue;
    const float len = std::sqrt(Dot(sum[v], sum[v]));
    n = len > 0 ? sum[v] * (1 / len) : Vec3{0, 0, 1};
  }
}

std::string NodeList(const HandModel& model) {
  std::string list;
  for (const HandNode& n : model.nodes()) list += (list.empty() ? "" : ", ") + n.name;
  return list;
}

// The joints' parents, nodes and corrections from the mapping file; false
// after an error naming the mapping file and the entry's line.
bool ApplyMap(const HandMap& map, const HandModel& model, const std::string& gltf_path, Skin* skin,
              Problems* problems) {
  bool ok = true;
  auto find = [&](const std::string& name) {
    int found = -1;
    for (int j = 0; j < skin->joint_count(); ++j) {
      if (skin->joints[j].name != name) continue;
      if (found >= 0) return -2;
      found = j;
    }
    return found;
  };
  auto unknown = [&](const std::string& name, int line, int found) {
    problems->AddError(
        map.path, line,
        found == -2 ? "joint '" + name + "': " + gltf_path + " has two joints of that name"
                    : "unknown joint '" + name + "': " + gltf_path + " has no joint of that name");
    ok = false;
  };
  for (const auto& [name, entry] : map.joints) {
    const int j = find(name);
    if (j < 0) {
      unknown(name, entry.line, j);
      continue;
    }
    SkinJoint& joint = skin->joints[j];
    if (!entry.parent.empty()) {
      const int parent = find(entry.parent);
      if (parent < 0) {
        unknown(entry.parent, entry.line, parent);
      } else {
        joint.parent = parent;
      }
    }
    joint.node = -1;
    if (!entry.node.empty()) {
      joint.node = model.FindNode(entry.node);
      if (joint.node < 0) {
        problems->AddError(map.path, entry.line,
                           "joint '" + name + "': unknown node '" + entry.node +
                               "' (the hand model's nodes: " + NodeList(model) + ")");
        ok = false;
      }
    }
    joint.correction = entry.correction;
  }
  return ok;
}

// Puts the joints parents first (remapping the vertices' joint indices);
// false when the parents form a cycle, with the cycle and where it starts.
bool SortJoints(Skin* skin, std::string* cycle, std::string* start_name) {
  const int n = skin->joint_count();
  std::vector<int> order, state(n, 0);  // 0 new, 1 on the path, 2 placed.
  for (int start = 0; start < n; ++start) {
    std::vector<int> path;
    for (int j = start; j >= 0 && state[j] != 2; j = skin->joints[j].parent) {
      if (state[j] == 1) {
        *cycle = *start_name = skin->joints[j].name;
        for (int k = skin->joints[j].parent; k != j; k = skin->joints[k].parent) {
          *cycle += " -> " + skin->joints[k].name;
        }
        *cycle += " -> " + skin->joints[j].name;
        return false;
      }
      state[j] = 1;
      path.push_back(j);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      state[*it] = 2;
      order.push_back(*it);
    }
  }
  std::vector<int> new_index(n);
  for (int i = 0; i < n; ++i) new_index[order[i]] = i;
  std::vector<SkinJoint> joints(n);
  for (int i = 0; i < n; ++i) {
    joints[i] = skin->joints[order[i]];
    if (joints[i].parent >= 0) joints[i].parent = new_index[joints[i].parent];
  }
  skin->joints = std::move(joints);
  for (auto& ji : skin->joint_indices) {
    for (uint8_t& j : ji) j = uint8_t(new_index[j]);
  }
  return true;
}

// A left rig seen in the mirror x -> -x: a right hand, its triangles wound
// the other way so that they still face out, its joints' frames still
// rotations (MirroredX).
void Mirror(Skin* skin) {
  for (Vec3& p : skin->mesh.positions) p.x = -p.x;
  for (Vec3& n : skin->mesh.normals) n.x = -n.x;
  for (size_t i = 0; i + 2 < skin->mesh.indices.size(); i += 3) {
    std::swap(skin->mesh.indices[i + 1], skin->mesh.indices[i + 2]);
  }
  for (SkinJoint& j : skin->joints) j.bind = MirroredX(j.bind);
}

void Place(const HandMap& map, Skin* skin) {
  if (map.mirror) Mirror(skin);
  const Transform& r = map.placement;
  for (Vec3& p : skin->mesh.positions) p = r.Apply(p * map.scale);
  for (Vec3& n : skin->mesh.normals) n = r.Rotate(n);
  for (SkinJoint& j : skin->joints) {
    const Vec3 t = r.Apply(j.bind.t * map.scale);
    j.bind = Transform{r.x, r.y, r.z, {0, 0, 0}} * j.bind;
    j.bind.t = t;
  }
}

}  // namespace

static Result<Skin> ParseGltfSkinUnguarded(std::string_view bytes, const std::string& path,
                                           const HandModel& model, const HandMap* map) {
  Result<Skin> result;
  Gltf g;
  g.path = path;
  const size_t slash = path.find_last_of('/');
  g.dir = slash == std::string::npos ? "" : path.substr(0, slash);
  g.problems = &result.problems;
  if (!internal::ReadContainer(bytes, &g)) return result;

  // The first node with a mesh and a skin.
  const json& nodes =
      g.doc.contains("nodes") && g.doc["nodes"].is_array() ? g.doc["nodes"] : json::array();
  uint64_t mesh_index = 0, skin_index = 0;
  bool found = false;
  for (const json& node : nodes) {
    if (node.is_object() && node.contains("mesh") && node.contains("skin")) {
      if (!internal::GetUint(node["mesh"], &mesh_index) ||
          !internal::GetUint(node["skin"], &skin_index)) {
        g.Error("a node's 'mesh' or 'skin' is not an index");
        return result;
      }
      found = true;
      break;
    }
  }
  if (!found) {
    g.Error("the glTF has no skinned mesh: a hand needs a skin (joints and weights)");
    return result;
  }
  const json* mesh = internal::Element(g, "meshes", mesh_index, "the skinned node");
  const json* skin_json = internal::Element(g, "skins", skin_index, "the skinned node");
  if (mesh == nullptr || skin_json == nullptr) return result;

  // Node parents, for the joints' tree and their placements.
  std::vector<int> parent(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i].is_object() || !nodes[i].contains("children")) continue;
    const json& children = nodes[i]["children"];
    if (!children.is_array()) {
      g.Error("node " + std::to_string(i) + ": 'children' must be an array");
      return result;
    }
    for (const json& c : children) {
      uint64_t child = 0;
      if (!internal::GetUint(c, &child) || child >= nodes.size() || parent[child] >= 0 ||
          child == i) {
        g.Error("node " + std::to_string(i) +
                " has a child that is no node, or one that "
                "already has a parent");
        return result;
      }
      parent[child] = int(i);
    }
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    size_t steps = 0;
    for (int p = parent[i]; p >= 0; p = parent[p]) {
      if (++steps > nodes.size()) {
        g.Error("the node hierarchy has a cycle through node " + std::to_string(i));
        return result;
      }
    }
  }

  // The joints.
  if (!skin_json->contains("joints") || !(*skin_json)["joints"].is_array() ||
      (*skin_json)["joints"].empty()) {
    g.Error("the skin has no joints");
    return result;
  }
  const json& joints = (*skin_json)["joints"];
  if (joints.size() > size_t(kMaxSkinJoints)) {
    g.Error("the skin has " + std::to_string(joints.size()) + " joints; at most " +
            std::to_string(kMaxSkinJoints) + " are allowed");
    return result;
  }
  const int joint_count = int(joints.size());
  std::vector<int> joint_of_node(nodes.size(), -1), node_of_joint(joint_count);
  Skin skin;
  skin.joints.resize(joint_count);
  for (int j = 0; j < joint_count; ++j) {
    uint64_t node = 0;
    if (!internal::GetUint(joints[j], &node) || node >= nodes.size() || !nodes[node].is_object() ||
        joint_of_node[node] >= 0) {
      g.Error("the skin's joint " + std::to_string(j) + " is no node, or a node listed twice");
      return result;
    }
    joint_of_node[node] = j;
    node_of_joint[j] = int(node);
    const json& n = nodes[node];
    skin.joints[j].name = n.contains("name") && n["name"].is_string()
                              ? n["name"].get<std::string>()
                              : "node" + std::to_string(node);
  }
  for (int j = 0; j < joint_count; ++j) {
    int p = parent[node_of_joint[j]];
    while (p >= 0 && joint_of_node[p] < 0) p = parent[p];
    skin.joints[j].parent = p >= 0 ? joint_of_node[p] : -1;
    skin.joints[j].node = map == nullptr ? model.FindNode(skin.joints[j].name) : -1;
  }

  // Bind placements: the inverses of the inverse bind matrices, or (without
  // them) the joints' placements in the file.
  std::vector<Mat4> binds(joint_count);
  if (skin_json->contains("inverseBindMatrices")) {
    uint64_t index = 0, count = 0;
    std::vector<double> values;
    if (!internal::GetField(g, *skin_json, "inverseBindMatrices", std::nullopt, "the skin",
                            &index) ||
        !internal::ReadAccessor(g, index, "MAT4", 16, Kind::kMatrix, "inverseBindMatrices", &values,
                                &count)) {
      return result;
    }
    if (count < uint64_t(joint_count)) {
      g.Error("the skin has " + std::to_string(joint_count) + " joints but " +
              std::to_string(count) + " inverse bind matrices");
      return result;
    }
    for (int j = 0; j < joint_count; ++j) {
      Mat4 ibm;
      std::copy(values.begin() + j * 16, values.begin() + j * 16 + 16, ibm.m);
      if (!Invert(ibm, &binds[j])) {
        g.Error("joint '" + skin.joints[j].name + "': its inverse bind matrix is singular");
        return result;
      }
    }
  } else {
    result.problems.AddWarning(path, 0,
                               "the skin has no inverseBindMatrices: the joints' placements in "
                               "the file are taken as the bind pose");
    for (int j = 0; j < joint_count; ++j) {
      for (int n = node_of_joint[j]; n >= 0; n = parent[n]) {
        Mat4 local;
        if (!LocalMatrix(g, nodes[n], uint64_t(n), &local)) {
          return result;
        }
        binds[j] = local * binds[j];
      }
    }
  }
  for (int j = 0; j < joint_count; ++j) {
    if (!Orthonormalise(binds[j], &skin.joints[j].bind)) {
      g.Error("joint '" + skin.joints[j].name +
              "': its bind matrix is degenerate or mirrored (a negative scale)");
      return result;
    }
  }

  // The vertices: every primitive of the mesh, merged.
  const std::string mesh_name = mesh->contains("name") && (*mesh)["name"].is_string()
                                    ? "mesh '" + (*mesh)["name"].get<std::string>() + "'"
                                    : "mesh " + std::to_string(mesh_index);
  if (!mesh->contains("primitives") || !(*mesh)["primitives"].is_array() ||
      (*mesh)["primitives"].empty()) {
    g.Error(mesh_name + " has no primitives");
    return result;
  }
  const json& primitives = (*mesh)["primitives"];
  for (size_t i = 0; i < primitives.size(); ++i) {
    const std::string what = mesh_name + " primitive " + std::to_string(i);
    Primitive p;
    if (!ReadPrimitive(g, primitives[i], what, &p) ||
        !AppendPrimitive(g, p, joint_count, what, &skin)) {
      return result;
    }
    if (skin.mesh.positions.size() > kMaxVertices || skin.mesh.indices.size() > 4 * kMaxVertices) {
      g.Error(mesh_name + " has too many vertices");
      return result;
    }
  }
  FillNormals(&skin.mesh);
  // A foreign rig's morph targets (a face's, say) are not ours to drive.
  if (map == nullptr && mesh->contains("extras") && (*mesh)["extras"].is_object() &&
      (*mesh)["extras"].contains("dactyl_correctives") &&
      !ReadCorrectives(g, *mesh, mesh_name, model, &skin)) {
    return result;
  }

  if (map != nullptr) {
    if (!ApplyMap(*map, model, path, &skin, &result.problems)) {
      return result;
    }
  }
  std::string cycle, start;
  if (!SortJoints(&skin, &cycle, &start)) {
    int line = 0;
    if (map != nullptr && map->joints.count(start)) line = map->joints.at(start).line;
    result.problems.AddError(map != nullptr ? map->path : path, line,
                             "the joints' parents form a cycle: " + cycle);
    return result;
  }
  if (map != nullptr) Place(*map, &skin);
  std::string why;
  if (!ValidateSkin(skin, model, &why)) {
    g.Error("not a valid skin: " + why);
    return result;
  }
  result.value = std::move(skin);
  return result;
}

Result<Skin> ParseGltfSkin(std::string_view bytes, const std::string& path, const HandModel& model,
                           const HandMap* map) {
  return internal::GuardJson<Skin>(path,
                                   [&] { return ParseGltfSkinUnguarded(bytes, path, model, map); });
}

Result<Skin> LoadGltfSkin(const std::string& path, const HandModel& model, const HandMap* map) {
  Result<Skin> result;
  std::string bytes;
  if (!ReadFile(path, &bytes, &result.problems)) return result;
  return ParseGltfSkin(bytes, path, model, map);
}

}  // namespace dactyl
