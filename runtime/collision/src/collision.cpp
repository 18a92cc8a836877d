// SPDX-License-Identifier: MIT
#include "dactyl/collision/collision.h"

#include <algorithm>
#include <cmath>

namespace dactyl {
namespace {

// The palm capsules' radius as a share of the palm's half thickness (the
// skin's palm is 24 mm thick).
constexpr float kPalmCapsuleScale = 0.857f;
// A digit's capsule: the skin's segment is round, 0.925 x `radius` (the
// mean of the segment meshes' elliptical cross-section).
constexpr float kSegmentCapsuleScale = 0.925f;
// How far apart the palm capsules' wrist ends are, as a share of their
// knuckle ends' (the heel of the hand is as wide as the wrist).
constexpr float kPalmBaseSpread = 0.65f;
// The forearm's two capsules: radius and distance from the axis as shares
// of its radius.
constexpr float kForearmCapsuleScale = 0.7f;
constexpr float kForearmCapsuleSide = 0.2f;

float Clamp01(float v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

bool IsFingerBase(const HandModel& model, int node, int palm) {
  const HandNode& n = model.nodes()[node];
  return n.parent == palm && n.name.rfind("thumb", 0) != 0;
}

}  // namespace

// Ericson, Real-Time Collision Detection, 5.1.9.
float SegmentDistanceSquared(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const float a = Dot(d1, d1), e = Dot(d2, d2), f = Dot(d2, r);
  float s = 0, t = 0;
  constexpr float kEpsilon = 1e-12f;
  if (a <= kEpsilon && e <= kEpsilon) {
    return Dot(r, r);
  }
  if (a <= kEpsilon) {
    t = Clamp01(f / e);
  } else {
    const float c = Dot(d1, r);
    if (e <= kEpsilon) {
      s = Clamp01(-c / a);
    } else {
      const float b = Dot(d1, d2);
      // a * e - b * b and b * f - c * e as |d1 x d2|^2 and
      // ((d1 x d2) x d2) . r: the same values without the cancellation
      // that loses them in floats when the segments are nearly parallel.
      const Vec3 n = Cross(d1, d2);
      const float denom = Dot(n, n);
      // Parallel only when the sine of the angle between them is below
      // 1e-5: nearly parallel segments still get their exact closest pair.
      s = denom > a * e * 1e-10f ? Clamp01(Dot(Cross(n, d2), r) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = Clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = Clamp01((b - c) / a);
      }
    }
  }
  const Vec3 diff = (p1 + d1 * s) - (p2 + d2 * t);
  return Dot(diff, diff);
}

CollisionModel::CollisionModel(const HandModel& model) {
  const int palm = model.FindNode("palm");
  for (int i = 0; i < model.node_count(); ++i) {
    const HandNode& node = model.nodes()[i];
    if (node.radius <= 0) continue;
    if (i == palm) {
      // One capsule over each finger's metacarpal, from near the wrist to
      // the knuckle, and one between each two of them: their union is a
      // rounded slab with valleys under 1.3 mm, the palm of the skin
      // (docs/hand-meshes.md).
      std::vector<int> bases;
      for (int k = 0; k < model.node_count(); ++k) {
        if (IsFingerBase(model, k, palm)) bases.push_back(k);
      }
      std::sort(bases.begin(), bases.end(), [&](int a, int b) {
        return model.nodes()[a].offset.x > model.nodes()[b].offset.x;
      });
      const float radius = node.radius * kPalmCapsuleScale;
      auto add = [&](Vec3 knuckle, const std::string& name) {
        capsules_.push_back({i,
                             "palm (" + name + ")",
                             {knuckle.x * kPalmBaseSpread, radius, 0},
                             {knuckle.x, knuckle.y - radius * 0.5f, 0},
                             radius});
      };
      auto finger = [&](int k) {
        const std::string& name = model.nodes()[k].name;
        return name.substr(0, name.find('_'));
      };
      for (size_t b = 0; b < bases.size(); ++b) {
        add(model.nodes()[bases[b]].offset, finger(bases[b]));
        if (b + 1 < bases.size()) {
          const Vec3 between =
              (model.nodes()[bases[b]].offset + model.nodes()[bases[b + 1]].offset) * 0.5f;
          add(between, finger(bases[b]) + "-" + finger(bases[b + 1]));
        }
      }
      continue;
    }
    if (node.length <= 0) continue;
    if (node.parent < 0) {
      // The forearm: two capsules side by side, a stadium 54 x 42 mm
      // across, ending one of their radii short of the wrist.
      const float radius = node.radius * kForearmCapsuleScale;
      const float side = node.radius * kForearmCapsuleSide;
      const float end = std::max(node.length - radius, 0.f);
      capsules_.push_back({i, node.name + " (radial)", {side, 0, 0}, {side, end, 0}, radius});
      capsules_.push_back({i, node.name + " (ulnar)", {-side, 0, 0}, {-side, end, 0}, radius});
      continue;
    }
    capsules_.push_back(
        {i, node.name, {0, 0, 0}, {0, node.length, 0}, node.radius * kSegmentCapsuleScale});
  }
  // Adjacent parts touch by construction and are not checked: a segment
  // and its parent, and a segment and its grandparent when its joint lies
  // within reach of the grandparent (the thumb's metacarpal sits on the
  // carpus, right above the forearm).
  const std::vector<HandNode>& nodes = model.nodes();
  auto adjacent = [&](int x, int y) {
    if (x == y || nodes[x].parent == y || nodes[y].parent == x) return true;
    for (const auto& [child, other] : {std::pair{x, y}, std::pair{y, x}}) {
      const int parent = nodes[child].parent;
      if (parent >= 0 && nodes[parent].parent == other) {
        const Vec3 o = nodes[child].offset;
        if (std::sqrt(Dot(o, o)) < nodes[child].radius + nodes[other].radius) {
          return true;
        }
      }
    }
    return false;
  };
  for (int a = 0; a < static_cast<int>(capsules_.size()); ++a) {
    for (int b = a + 1; b < static_cast<int>(capsules_.size()); ++b) {
      if (!adjacent(capsules_[a].node, capsules_[b].node)) pairs_.push_back({a, b});
    }
  }
}

void CollisionModel::Check(const Transform* nodes, float tolerance,
                           std::vector<Contact>* out) const {
  out->clear();
  for (const auto& [a, b] : pairs_) {
    const CollisionCapsule& ca = capsules_[a];
    const CollisionCapsule& cb = capsules_[b];
    const Transform& ta = nodes[ca.node];
    const Transform& tb = nodes[cb.node];
    const float reach = ca.radius + cb.radius - tolerance;
    const float d2 =
        SegmentDistanceSquared(ta.Apply(ca.a), ta.Apply(ca.b), tb.Apply(cb.a), tb.Apply(cb.b));
    if (reach > 0 && d2 < reach * reach) {
      out->push_back({a, b, ca.radius + cb.radius - std::sqrt(d2)});
    }
  }
  std::sort(out->begin(), out->end(),
            [](const Contact& x, const Contact& y) { return x.depth > y.depth; });
}

}  // namespace dactyl
