// SPDX-License-Identifier: MIT
#include "dactyl/transition_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "dactyl/sample.h"

namespace dactyl {
namespace {

float Length(Vec3 v) { return std::sqrt(Dot(v, v)); }

bool IsAncestorOrSelf(const HandModel& model, int ancestor, int node) {
  for (int n = node; n >= 0; n = model.nodes()[n].parent) {
    if (n == ancestor) return true;
  }
  return false;
}

// (DOF, bound) for every channel of `node`: how fast a point `distance`
// from the node's joint can move per unit of the DOF.
void AddChannels(const HandModel& model, int node, float distance,
                 std::vector<std::pair<int, float>>* out) {
  for (int k = model.channel_begin(node); k < model.channel_begin(node + 1); ++k) {
    const ChannelFactor& f = model.channel_factors()[k];
    const bool rotates = model.channels()[k].kind == Channel::Kind::kRotate;
    out->push_back({f.dof, std::fabs(f.factor) * (rotates ? distance : 1.f)});
  }
}

// The speed bounds of one capsule's points relative to `frame` (the palm):
// the channels between its node and the lowest common ancestor move it
// about their joints, and those between `frame` and that ancestor move the
// frame, which turns the capsule about their joints as seen from it.
std::vector<std::pair<int, float>> CapsuleReach(const HandModel& model,
                                                const CollisionCapsule& capsule,
                                                int frame) {
  const std::vector<HandNode>& nodes = model.nodes();
  int common = frame;
  while (common >= 0 && !IsAncestorOrSelf(model, common, capsule.node)) {
    common = nodes[common].parent;
  }
  std::vector<std::pair<int, float>> reach;
  float distance = std::max(Length(capsule.a), Length(capsule.b));
  for (int n = capsule.node; n != common && n >= 0; n = nodes[n].parent) {
    AddChannels(model, n, distance, &reach);
    distance += Length(nodes[n].offset);
  }
  // `distance` now bounds the capsule's points from the common joint.
  for (int n = frame; n != common && n >= 0; n = nodes[n].parent) {
    float joint = 0;  // From the common joint to n's joint.
    for (int m = n; m != common && m >= 0; m = nodes[m].parent) {
      joint += Length(nodes[m].offset);
    }
    AddChannels(model, n, distance + joint, &reach);
  }
  return reach;
}

// The knuckle of the planar finger `node` belongs to (a kKnuckle child of
// `frame` reached through hinges only), or -1.
int PlanarKnuckle(const HandModel& model, int node, int frame) {
  int n = node;
  while (n >= 0 && model.joint_shape(n) == HandModel::JointShape::kHinge) {
    n = model.nodes()[n].parent;
  }
  if (n < 0 || model.joint_shape(n) != HandModel::JointShape::kKnuckle ||
      model.nodes()[n].parent != frame) {
    return -1;
  }
  return n;
}

// sin of the largest angle between two planes whose angles move linearly
// from (a0, b0) to (a1, b1).
float LargestSine(float a0, float b0, float a1, float b1) {
  const float widest = std::max(std::fabs(b0 - a0), std::fabs(b1 - a1));
  return widest >= 1.5707963f ? 1.f : std::sin(widest);
}

// The least |distance| of the point (x, y) from a plane through (ox, oy)
// whose normal (cos, sin, 0) turns between the angles of `s` (less than half
// a turn apart): at an end, unless it passes through the point.
template <typename Spread>
float LeastDistance(float x, float y, float ox, float oy, const Spread& s) {
  const float d0 = (x - ox) * s.cos[0] + (y - oy) * s.sin[0];
  const float d1 = (x - ox) * s.cos[1] + (y - oy) * s.sin[1];
  if ((d0 > 0) != (d1 > 0) || std::fabs(s.angle[1] - s.angle[0]) >= 3.1415926f) return 0;
  return std::min(std::fabs(d0), std::fabs(d1));
}

}  // namespace

TransitionSweeper::TransitionSweeper(const HandModel& model,
                                     const CollisionModel& collisions)
    : model_(&model), collisions_(&collisions), capsules_(collisions) {
  int frame = model.FindNode("palm");
  if (frame < 0) frame = 0;
  std::vector<int> finger_of_knuckle(model.node_count(), -1);
  for (const CollisionCapsule& c : collisions.capsules()) {
    // On a planar finger when its axis lies in the node's x = 0 plane.
    const int knuckle = c.a.x == 0 && c.b.x == 0 ? PlanarKnuckle(model, c.node, frame) : -1;
    capsule_finger_.push_back(-1);
    capsule_span_.push_back(0);
    if (knuckle < 0) continue;
    if (finger_of_knuckle[knuckle] < 0) {
      const int k = model.channel_begin(knuckle);  // The spread: about z.
      finger_of_knuckle[knuckle] = static_cast<int>(fingers_.size());
      fingers_.push_back({model.channel_factors()[k].dof, model.channel_factors()[k].factor,
                          model.nodes()[knuckle].offset.x, model.nodes()[knuckle].offset.y});
    }
    capsule_finger_.back() = finger_of_knuckle[knuckle];
    float span = std::max(Length(c.a), Length(c.b));
    for (int n = c.node; n != knuckle; n = model.nodes()[n].parent) {
      span += Length(model.nodes()[n].offset);
    }
    capsule_span_.back() = span;
  }
  // Each pair's speeds are taken relative to the lowest node above both
  // of its capsules: motion both share cannot bring them together.
  std::map<std::pair<int, int>, int> reach_of;  // (capsule, frame) -> reach_.
  auto reach_index = [&](int capsule, int from) {
    auto [it, fresh] = reach_of.try_emplace({capsule, from}, static_cast<int>(reach_.size()));
    if (fresh) reach_.push_back(CapsuleReach(model, collisions.capsules()[capsule], from));
    return it->second;
  };
  for (const auto& [ca, cb] : collisions.pairs()) {
    const int na = collisions.capsules()[ca].node, nb = collisions.capsules()[cb].node;
    int common = na;
    while (common >= 0 && !IsAncestorOrSelf(model, common, nb)) common = model.nodes()[common].parent;
    if (common < 0) common = frame;
    pair_reach_.push_back({reach_index(ca, common), reach_index(cb, common)});
  }
  reach_speed_.resize(reach_.size());
  spreads_.resize(fingers_.size());
  pair_speed_.resize(collisions.pair_count());
  deepest_.resize(collisions.pair_count());
  deepest_at_.resize(collisions.pair_count());
}

void TransitionSweeper::SetSpreads(const Phase& a, const Phase& b) {
  for (size_t f = 0; f < fingers_.size(); ++f) {
    Spread& s = spreads_[f];
    s.angle[0] = a[fingers_[f].dof] * fingers_[f].factor;
    s.angle[1] = b[fingers_[f].dof] * fingers_[f].factor;
    for (int e = 0; e < 2; ++e) {
      s.cos[e] = std::cos(s.angle[e]);
      s.sin[e] = std::sin(s.angle[e]);
    }
  }
}

float TransitionSweeper::PlaneBound(int pair, const Phase& a, const Phase& b) {
  SetSpreads(a, b);
  return PlaneBoundOfSweep(pair);
}

float TransitionSweeper::PlaneBoundOfSweep(int pair) const {
  const auto [ca, cb] = collisions_->pairs()[pair];
  const int fa = capsule_finger_[ca], fb = capsule_finger_[cb];
  if (fa < 0 || fb < 0 || fa == fb) return -std::numeric_limits<float>::infinity();
  const PlanarFinger& a = fingers_[fa];
  const PlanarFinger& b = fingers_[fb];
  const Spread& sa = spreads_[fa];
  const Spread& sb = spreads_[fb];
  const float sine = LargestSine(sa.angle[0], sb.angle[0], sa.angle[1], sb.angle[1]);
  // A's points from B's plane, and B's from A's: the better of the two.
  const float a_from_b = LeastDistance(a.x, a.y, b.x, b.y, sb) - capsule_span_[ca] * sine;
  const float b_from_a = LeastDistance(b.x, b.y, a.x, a.y, sa) - capsule_span_[cb] * sine;
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  return std::max(a_from_b, b_from_a) - capsules[ca].radius - capsules[cb].radius;
}

bool TransitionSweeper::NeedsRefinement(float g0, float g1, float h, int pair,
                                        float tolerance) const {
  const float drift = h * pair_speed_[pair];
  return (g0 + g1 - drift) * 0.5f < -tolerance &&
         drift * 0.5f > kMaxHiddenPenetration;
}

void TransitionSweeper::Record(int pair, float separation, float s,
                               float tolerance) {
  if (separation < -tolerance && separation < deepest_[pair]) {
    deepest_[pair] = separation;
    deepest_at_[pair] = s;
  }
}

void TransitionSweeper::Split(const Item& item, float gm, float tolerance) {
  const Interval& span = intervals_[item.interval];
  const float mid = (span.s0 + span.s1) * 0.5f;
  const float h = mid - span.s0;
  const float ends[2][2] = {{item.g0, gm}, {gm, item.g1}};
  for (int half = 0; half < 2; ++half) {
    if (!NeedsRefinement(ends[half][0], ends[half][1], h, item.pair, tolerance)) {
      continue;
    }
    int& child = child_[item.interval * 2 + half];
    if (child < 0) {
      child = static_cast<int>(next_intervals_.size());
      next_intervals_.push_back(half == 0 ? Interval{span.s0, mid}
                                          : Interval{mid, span.s1});
    }
    next_items_.push_back({child, item.pair, ends[half][0], ends[half][1]});
  }
}

SweepEnd TransitionSweeper::Prepare(const Phase& pose) {
  SweepEnd end{pose, {}};
  poses_.Resize(1);
  poses_.Set(0, pose);
  capsules_.Compute(*model_, poses_);
  ++poses_evaluated_;
  separations_.resize(static_cast<size_t>(collisions_->pair_count()) *
                      capsules_.stride());
  capsules_.PairSeparations(separations_.data());
  for (int p = 0; p < collisions_->pair_count(); ++p) {
    end.separations.push_back(separations_[static_cast<size_t>(p) * capsules_.stride()]);
  }
  return end;
}

void TransitionSweeper::Sweep(const SweepEnd& from, const SweepEnd& to,
                              float tolerance, std::vector<SweptContact>* out) {
  out->clear();
  const Phase& a = from.pose;
  const Phase& b = to.pose;
  // Speed bounds along this path.
  for (size_t r = 0; r < reach_.size(); ++r) {
    float v = 0;
    for (const auto& [dof, k] : reach_[r]) v += std::fabs(b[dof] - a[dof]) * k;
    reach_speed_[r] = v;
  }
  SetSpreads(a, b);
  const std::vector<std::pair<int, int>>& pairs = collisions_->pairs();
  const int pair_count = static_cast<int>(pairs.size());
  std::fill(deepest_.begin(), deepest_.end(), 0.f);
  intervals_.assign(1, {0.f, 1.f});
  items_.clear();
  bool found_any = false;
  for (int p = 0; p < pair_count; ++p) {
    pair_speed_[p] = reach_speed_[pair_reach_[p].first] + reach_speed_[pair_reach_[p].second];
    const float g0 = from.separations[p], g1 = to.separations[p];
    Record(p, g0, 0, tolerance);
    Record(p, g1, 1, tolerance);
    if (deepest_[p] < 0) {  // Collides at an end already.
      found_any = true;
      continue;
    }
    if (NeedsRefinement(g0, g1, 1, p, tolerance) && PlaneBoundOfSweep(p) < -tolerance) {
      items_.push_back({0, p, g0, g1});
    }
  }
  if (found_any && first_only_) items_.clear();

  // Later levels: the midpoints of the intervals some pair still needs.
  while (!items_.empty()) {
    poses_.Resize(static_cast<int>(intervals_.size()));
    for (size_t i = 0; i < intervals_.size(); ++i) {
      const float mid = (intervals_[i].s0 + intervals_[i].s1) * 0.5f;
      poses_.SetLerp(static_cast<int>(i), a, b, mid);
    }
    capsules_.Compute(*model_, poses_);
    poses_evaluated_ += poses_.size();
    next_intervals_.clear();
    next_items_.clear();
    child_.assign(intervals_.size() * 2, -1);
    tests_.clear();
    for (const Item& item : items_) {
      const auto [ca, cb] = pairs[item.pair];
      tests_.push_back({item.interval, ca, cb});
    }
    midpoint_separations_.resize(tests_.size());
    capsules_.Separations(tests_.data(), static_cast<int>(tests_.size()),
                          midpoint_separations_.data());
    for (size_t i = 0; i < items_.size(); ++i) {
      const Item& item = items_[i];
      if (deepest_[item.pair] < 0) continue;  // Found colliding meanwhile.
      const float gm = midpoint_separations_[i];
      const Interval& span = intervals_[item.interval];
      Record(item.pair, gm, (span.s0 + span.s1) * 0.5f, tolerance);
      if (trace_ != nullptr) trace_->push_back({(span.s0 + span.s1) * 0.5f, item.pair});
      if (deepest_[item.pair] < 0) {
        found_any = true;
        continue;
      }
      Split(item, gm, tolerance);
    }
    if (found_any && first_only_) break;
    std::swap(intervals_, next_intervals_);
    std::swap(items_, next_items_);
  }

  for (int p = 0; p < pair_count; ++p) {
    if (deepest_[p] < 0) {
      out->push_back({{pairs[p].first, pairs[p].second, -deepest_[p]}, deepest_at_[p]});
    }
  }
  std::sort(out->begin(), out->end(), [](const SweptContact& x, const SweptContact& y) {
    return x.contact.depth > y.contact.depth;
  });
}

std::vector<SweptContact> SweepTimeline(const CollisionModel& collisions,
                                        const HandModel& model,
                                        const Timeline& timeline, float start,
                                        float end, float tolerance) {
  TransitionSweeper sweeper(model, collisions);
  std::vector<SweptContact> deepest, stretch;
  const std::vector<TimelineKey>& keys = timeline.keys;
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    const float t0 = std::max(start, keys[k].time);
    const float t1 = std::min(end, keys[k + 1].time);
    if (t1 < t0 || (t1 == t0 && k > 0)) continue;
    Phase a, b;
    SampleTimeline(timeline, t0, &a);
    SampleTimeline(timeline, t1, &b);
    sweeper.Sweep(a, b, tolerance, &stretch);
    for (const SweptContact& c : stretch) {
      auto same = [&](const SweptContact& d) {
        return d.contact.capsule_a == c.contact.capsule_a &&
               d.contact.capsule_b == c.contact.capsule_b;
      };
      // The path fraction as a time: exact where the stretch moves at a
      // steady speed, within the stretch where it eases.
      const SweptContact timed{c.contact, t0 + (t1 - t0) * c.time};
      auto it = std::find_if(deepest.begin(), deepest.end(), same);
      if (it == deepest.end()) {
        deepest.push_back(timed);
      } else if (c.contact.depth > it->contact.depth) {
        *it = timed;
      }
    }
  }
  std::sort(deepest.begin(), deepest.end(), [](const SweptContact& x, const SweptContact& y) {
    return x.contact.depth > y.contact.depth;
  });
  return deepest;
}

}  // namespace dactyl
