// SPDX-License-Identifier: MIT
#include "dactyl/collision/skin_fit.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "dactyl/model/forward_kinematics.h"

namespace dactyl {
namespace {

constexpr float kPi = 3.14159265f;
// Capsule surface samples: rings along the axis and points around.
constexpr int kRings = 12, kAround = 16;
// A sample within this of another capsule's surface (or inside it) is
// where two parts meet, not exposed.
constexpr float kExposedMargin = 0.0015f;
// A sample is under the skin it stands for when such a skin vertex lies
// within this (a capsule standing out of its skin by more would leave that
// skin inside it, which the other distance measures).
constexpr float kNearSkin = 0.003f;
// The hash grid's cell (m).
constexpr float kCell = 0.004f;

Vec3 Normalized(Vec3 a) {
  const float l = Length(a);
  return l > 0 ? a * (1 / l) : Vec3{0, 1, 0};
}

// Distance from p to the capsule's surface (negative inside).
float CapsuleDistance(Vec3 p, Vec3 a, Vec3 b, float radius) {
  const Vec3 ab = b - a;
  const float len2 = Dot(ab, ab);
  const float t = len2 > 0 ? std::clamp(Dot(p - a, ab) / len2, 0.f, 1.f) : 0.f;
  return Length(p - (a + ab * t)) - radius;
}

struct GridKey {
  int x, y, z;
  bool operator==(const GridKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct GridHash {
  size_t operator()(const GridKey& k) const {
    return (static_cast<size_t>(k.x) * 73856093u) ^ (static_cast<size_t>(k.y) * 19349663u) ^
           (static_cast<size_t>(k.z) * 83492791u);
  }
};
GridKey KeyOf(Vec3 p) {
  return {static_cast<int>(std::floor(p.x / kCell)), static_cast<int>(std::floor(p.y / kCell)),
          static_cast<int>(std::floor(p.z / kCell))};
}

}  // namespace

std::vector<CapsuleFit> MeasureSkinFit(const CollisionModel& collisions, const Skin& skin,
                                       const std::vector<int>& tint_nodes, const Transform* nodes,
                                       const std::vector<Vec3>& positions,
                                       const std::vector<Vec3>& normals, float min_weight) {
  const std::vector<CollisionCapsule>& capsules = collisions.capsules();
  const int count = static_cast<int>(capsules.size());
  std::vector<Vec3> a(count), b(count);
  for (int c = 0; c < count; ++c) {
    a[c] = nodes[capsules[c].node].Apply(capsules[c].a);
    b[c] = nodes[capsules[c].node].Apply(capsules[c].b);
  }
  std::vector<CapsuleFit> fits(count);
  for (int c = 0; c < count; ++c) fits[c].capsule = c;

  // Each skin vertex bound to one node: the capsule it stands for.
  std::vector<int> owner(skin.vertex_count(), -1);
  for (int v = 0; v < skin.vertex_count(); ++v) {
    float share[kMaxNodes] = {};
    int best_node = -1;
    for (int k = 0; k < kMaxSkinInfluences; ++k) {
      const int node = tint_nodes[skin.joint_indices[v][k]];
      if (node < 0 || node >= kMaxNodes) continue;
      share[node] += skin.weights[v][k];
      if (best_node < 0 || share[node] > share[best_node]) best_node = node;
    }
    if (best_node < 0 || share[best_node] < min_weight) continue;
    float nearest = 1e9f;
    for (int c = 0; c < count; ++c) {
      if (capsules[c].node != best_node) continue;
      const float d = CapsuleDistance(positions[v], a[c], b[c], capsules[c].radius);
      if (owner[v] < 0 || std::abs(d) < std::abs(nearest)) {
        owner[v] = c;
        nearest = d;
      }
    }
    if (owner[v] < 0) continue;
    CapsuleFit& fit = fits[owner[v]];
    ++fit.skin_vertices;
    fit.skin_to_capsule = std::max(fit.skin_to_capsule, std::abs(nearest));
  }

  // Exposed points of each capsule's surface, to the nearest skin vertex
  // it stands for, along that vertex's normal.
  std::unordered_map<GridKey, std::vector<int>, GridHash> grid;
  for (int v = 0; v < skin.vertex_count(); ++v) {
    if (owner[v] >= 0) grid[KeyOf(positions[v])].push_back(v);
  }
  for (int c = 0; c < count; ++c) {
    const Vec3 axis = b[c] - a[c];
    const Vec3 dir = Normalized(Length(axis) > 0 ? axis : Vec3{0, 1, 0});
    const Vec3 side =
        Normalized(Cross(dir, std::abs(dir.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
    const Vec3 up = Cross(dir, side);
    const float r = capsules[c].radius;
    for (int ring = 0; ring <= kRings; ++ring) {
      // Rings over the cylinder and the two hemispheres' first halves.
      const float s = -0.5f + 2.f * ring / kRings;  // -0.5 .. 1.5 of the length.
      for (int k = 0; k < kAround; ++k) {
        const float angle = 2 * kPi * k / kAround;
        const Vec3 radial = side * std::cos(angle) + up * std::sin(angle);
        Vec3 p;
        if (s < 0) {
          const float phi = -s * kPi;  // Up to 90 degrees over the end.
          p = a[c] + (radial * std::cos(phi) - dir * std::sin(phi)) * r;
        } else if (s > 1) {
          const float phi = (s - 1) * kPi;
          p = b[c] + (radial * std::cos(phi) + dir * std::sin(phi)) * r;
        } else {
          p = a[c] + axis * s + radial * r;
        }
        bool exposed = true;
        for (int o = 0; o < count && exposed; ++o) {
          if (o != c && CapsuleDistance(p, a[o], b[o], capsules[o].radius) < kExposedMargin) {
            exposed = false;
          }
        }
        if (!exposed) continue;
        const GridKey key = KeyOf(p);
        int nearest = -1;
        float nearest2 = 1e9f;
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dz = -1; dz <= 1; ++dz) {
              const auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
              if (it == grid.end()) continue;
              for (int v : it->second) {
                const Vec3 d = positions[v] - p;
                if (Dot(d, d) < nearest2) {
                  nearest2 = Dot(d, d);
                  nearest = v;
                }
              }
            }
          }
        }
        // Only where the nearest skin is this capsule's (elsewhere the
        // point lies under a fillet or another part's skin).
        if (nearest < 0 || owner[nearest] != c || nearest2 > kNearSkin * kNearSkin) continue;
        CapsuleFit& fit = fits[c];
        ++fit.surface_samples;
        const float along = std::abs(Dot(positions[nearest] - p, normals[nearest]));
        fit.capsule_to_skin = std::max(fit.capsule_to_skin, along);
      }
    }
  }
  return fits;
}

}  // namespace dactyl
