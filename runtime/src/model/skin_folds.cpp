// SPDX-License-Identifier: MIT
#include "dactyl/model/skin_folds.h"

#include <algorithm>
#include <array>
#include <map>
#include <unordered_map>

namespace dactyl {
namespace {

// A vertex a corrective shape moves more than this (metres) is taken to
// fold.
constexpr float kCorrectedLength = 0.0001f;

// Each vertex's number among the distinct positions (glTF files split
// vertices along seams of normals or colours; the surface is still closed).
std::vector<uint32_t> WeldedVertices(const Mesh& mesh) {
  std::map<std::array<float, 3>, uint32_t> seen;
  std::vector<uint32_t> welded(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    welded[v] =
        seen.emplace(std::array<float, 3>{p.x, p.y, p.z}, uint32_t(seen.size())).first->second;
  }
  return welded;
}

}  // namespace

bool IsClosedAndOutward(const Mesh& mesh) {
  if (mesh.indices.empty()) return false;
  const std::vector<uint32_t> welded = WeldedVertices(mesh);
  const auto key = [](uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; };
  std::unordered_map<uint64_t, int> edges;  // Directed edge -> how many triangles run along it.
  double volume = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const uint32_t w[3] = {welded[i[0]], welded[i[1]], welded[i[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;  // Degenerate: no surface.
    for (int k = 0; k < 3; ++k) ++edges[key(w[k], w[(k + 1) % 3])];
    volume += Dot(mesh.positions[i[0]], Cross(mesh.positions[i[1]], mesh.positions[i[2]]));
  }
  for (const auto& [edge, count] : edges) {
    const auto back = edges.find(key(uint32_t(edge & 0xffffffffu), uint32_t(edge >> 32)));
    if (count != 1 || back == edges.end() || back->second != 1) return false;
  }
  return volume > 0;
}

std::vector<bool> FoldingTriangles(const Skin& skin, const HandModel& model) {
  const int triangles = skin.mesh.triangle_count();
  const int palm = model.FindNode("palm"), thumb = model.FindNode("thumb_1");
  if (palm < 0 || thumb < 0 || !IsClosedAndOutward(skin.mesh)) {
    return std::vector<bool>(triangles, true);
  }
  // What each node is to the rule: the heel (palm, forearm), the thumb
  // (thumb_1 and its children) or another digit.
  enum Role { kHeel, kThumb, kDigit };
  std::vector<Role> roles(model.node_count(), kDigit);
  for (int n = 0; n < model.node_count(); ++n) {
    const int parent = model.nodes()[n].parent;
    if (n == palm || n == model.FindNode("forearm")) {
      roles[n] = kHeel;
    } else if (n == thumb || (parent >= 0 && roles[parent] == kThumb)) {
      roles[n] = kThumb;  // Parents come first.
    }
  }
  const std::vector<int> joint_nodes = TintNodes(skin);
  const std::vector<uint32_t>& indices = skin.mesh.indices;
  const std::vector<Vec3>& p = skin.mesh.positions;
  const std::vector<Vec3>& n = skin.mesh.normals;
  // The skin a corrective shape moves (the wrist's crease it lifts, at the
  // wrist's limits) may fold too.
  std::vector<bool> corrected(skin.vertex_count(), false);
  for (const SkinCorrective& c : skin.correctives) {
    for (int v = 0; v < skin.vertex_count(); ++v) {
      if (Dot(c.offsets[v], c.offsets[v]) > kCorrectedLength * kCorrectedLength)
        corrected[v] = true;
    }
  }
  std::vector<bool> folding(triangles, false);
  for (int t = 0; t < triangles; ++t) {
    const uint32_t* i = &indices[3 * t];
    // The nodes the triangle's vertices are weighted to.
    int nodes[3 * kMaxSkinInfluences], count = 0;
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < kMaxSkinInfluences; ++k) {
        const int node = joint_nodes[skin.joint_indices[i[c]][k]];
        if (skin.weights[i[c]][k] <= 0 || node < 0) continue;
        if (std::find(nodes, nodes + count, node) == nodes + count) nodes[count++] = node;
      }
    }
    int heel = 0, thumbs = 0, digits = 0;
    for (int k = 0; k < count; ++k) {
      const Role role = roles[nodes[k]];
      heel += role == kHeel, thumbs += role == kThumb, digits += role == kDigit;
    }
    // The heel with the thumb (the thenar pad, the thumb's web) or with two
    // digits (the webs between fingers). The wrist's fillet (palm with
    // forearm) folds its crease inward, under skin that stays in front: at
    // both wrist limits, from four views, culling it changes no pixel
    // (skin_culling_tests.cpp), and it would double the cost of the split.
    const bool heel_fold = heel > 0 && (thumbs > 0 || digits > 1);
    const Vec3 face = Cross(p[i[1]] - p[i[0]], p[i[2]] - p[i[0]]);
    folding[t] = heel_fold || corrected[i[0]] || corrected[i[1]] || corrected[i[2]] ||
                 Dot(face, n[i[0]] + n[i[1]] + n[i[2]]) < 0;
  }
  // And their neighbours (a vertex in common): where the thumb presses
  // into the palm the palm's own skin beside the fold turns too.
  std::vector<bool> near_fold(skin.vertex_count(), false);
  for (int t = 0; t < triangles; ++t) {
    for (int c = 0; c < 3 && folding[t]; ++c) near_fold[indices[3 * t + c]] = true;
  }
  for (int t = 0; t < triangles; ++t) {
    const uint32_t* i = &indices[3 * t];
    if (near_fold[i[0]] || near_fold[i[1]] || near_fold[i[2]]) folding[t] = true;
  }
  return folding;
}

SkinFaceOrder OrderSkinFaces(const Skin& skin, const HandModel& model) {
  const std::vector<bool> folding = FoldingTriangles(skin, model);
  SkinFaceOrder order;
  order.indices.reserve(skin.mesh.indices.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t t = 0; t < folding.size(); ++t) {
      if (folding[t] != (pass == 0)) continue;
      order.indices.insert(order.indices.end(), skin.mesh.indices.begin() + 3 * t,
                           skin.mesh.indices.begin() + 3 * t + 3);
      if (pass == 0) ++order.double_sided_triangles;
    }
  }
  return order;
}

}  // namespace dactyl
