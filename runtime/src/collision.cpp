// SPDX-License-Identifier: MIT
#include "dactyl/collision.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "dactyl/forward_kinematics.h"
#include "dactyl/sample.h"

namespace dactyl {
namespace {

// The palm capsules' radius as a share of the palm's half thickness.
constexpr float kPalmCapsuleScale = 0.75f;
// A digit's mesh has an elliptical cross-section, `radius` wide and 0.85 x
// `radius` deep (docs/hand-meshes.md); the capsule fitted to it takes the
// mean of the two.
constexpr float kSegmentCapsuleScale = 0.925f;

float Clamp01(float v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

// Squared distance between segments p1-q1 and p2-q2 (Ericson, Real-Time
// Collision Detection, 5.1.9).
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
      const float denom = a * e - b * b;
      s = denom > kEpsilon ? Clamp01((b * f - c * e) / denom) : 0;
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

bool IsFingerBase(const HandModel& model, int node, int palm) {
  const HandNode& n = model.nodes()[node];
  return n.parent == palm && n.name.rfind("thumb", 0) != 0;
}

}  // namespace

CollisionModel::CollisionModel(const HandModel& model) {
  const int palm = model.FindNode("palm");
  for (int i = 0; i < model.node_count(); ++i) {
    const HandNode& node = model.nodes()[i];
    if (node.radius <= 0) continue;
    if (i == palm) {
      // Four capsules, one over each finger's metacarpal, from near the
      // wrist to the knuckle; their union is a rounded slab a little thinner
      // than the palm's mesh (contact with the skin is allowed).
      for (int k = 0; k < model.node_count(); ++k) {
        if (!IsFingerBase(model, k, palm)) continue;
        const Vec3 knuckle = model.nodes()[k].offset;
        capsules_.push_back({i, "palm (" + model.nodes()[k].name.substr(0, model.nodes()[k].name.find('_')) + ")",
                             {knuckle.x * 0.8f, node.radius, 0},
                             {knuckle.x, knuckle.y - node.radius * 0.5f, 0},
                             node.radius * kPalmCapsuleScale});
      }
      continue;
    }
    if (node.length <= 0) continue;
    // The forearm's capsule ends one radius short of the wrist, so that its
    // rounded end meets the palm instead of swallowing the thumb's base.
    const float end = node.parent < 0 ? std::max(node.length - node.radius, 0.f)
                                      : node.length;
    const float radius = node.parent < 0 ? node.radius
                                         : node.radius * kSegmentCapsuleScale;
    capsules_.push_back({i, node.name, {0, 0, 0}, {0, end, 0}, radius});
  }
  // Adjacent parts touch by construction and are not checked: a segment
  // and its parent, and a segment and its grandparent when its joint lies
  // within reach of the grandparent (the thumb's metacarpal sits on the
  // carpus, right above the forearm).
  const std::vector<HandNode>& nodes = model.nodes();
  auto adjacent = [&](int x, int y) {
    if (x == y || nodes[x].parent == y || nodes[y].parent == x) return true;
    for (const auto [child, other] : {std::pair{x, y}, std::pair{y, x}}) {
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
    const float d2 = SegmentDistanceSquared(ta.Apply(ca.a), ta.Apply(ca.b),
                                            tb.Apply(cb.a), tb.Apply(cb.b));
    if (reach > 0 && d2 < reach * reach) {
      out->push_back({a, b, ca.radius + cb.radius - std::sqrt(d2)});
    }
  }
  std::sort(out->begin(), out->end(),
            [](const Contact& x, const Contact& y) { return x.depth > y.depth; });
}

std::vector<SweptContact> SweepTimeline(const CollisionModel& collisions,
                                        const HandModel& model,
                                        const Timeline& timeline, float start,
                                        float end, float tolerance) {
  const int n = model.node_count();
  std::vector<Transform> prev(n), next(n);
  std::vector<Contact> contacts;
  std::map<std::pair<int, int>, SweptContact> deepest;
  auto record = [&](const std::vector<Transform>& nodes, float t) {
    collisions.Check(nodes.data(), tolerance, &contacts);
    for (const Contact& c : contacts) {
      SweptContact& d = deepest[{c.capsule_a, c.capsule_b}];
      if (c.depth > d.contact.depth) d = {c, t};
    }
  };
  // The largest distance any capsule end moves between two poses.
  auto motion = [&](const std::vector<Transform>& x, const std::vector<Transform>& y) {
    float worst = 0;
    for (const CollisionCapsule& c : collisions.capsules()) {
      for (const Vec3& p : {c.a, c.b}) {
        const Vec3 d = x[c.node].Apply(p) - y[c.node].Apply(p);
        worst = std::max(worst, Dot(d, d));
      }
    }
    return std::sqrt(worst);
  };
  Phase pose;
  SampleTimeline(timeline, start, &pose);
  ComputeForwardKinematics(model, pose, prev.data(), n);
  record(prev, start);
  float t = start;
  float step = std::max((end - start) / 16, 1e-4f);
  while (t < end) {
    float t_next = std::min(t + step, end);
    for (;;) {
      SampleTimeline(timeline, t_next, &pose);
      ComputeForwardKinematics(model, pose, next.data(), n);
      if (motion(prev, next) <= kMaxStepMotion || t_next - t < 1e-6f) break;
      t_next = t + (t_next - t) / 2;
    }
    record(next, t_next);
    step = std::max(t_next - t, 1e-6f) * 2;  // Try a longer step next time.
    t = t_next;
    std::swap(prev, next);
  }
  std::vector<SweptContact> result;
  for (const auto& [pair, contact] : deepest) result.push_back(contact);
  std::sort(result.begin(), result.end(), [](const SweptContact& x, const SweptContact& y) {
    return x.contact.depth > y.contact.depth;
  });
  return result;
}

}  // namespace dactyl
