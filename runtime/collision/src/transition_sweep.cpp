// SPDX-License-Identifier: MIT
#include "transition_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "cpu_dispatch.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "model/fast_trig.h"
#include "sweep_refinement.h"

namespace dactyl {
namespace {

using internal::NeedsRefinement;
using internal::RefinedEighths;

bool IsAncestorOrSelf(const HandModel& model, int ancestor, int node) {
  for (int n = node; n >= 0; n = model.nodes()[n].parent) {
    if (n == ancestor) return true;
  }
  return false;
}

// The lowest node that is `a` or above it and also `b` or above it; -1
// when they share none.
int LowestCommonAncestor(const HandModel& model, int a, int b) {
  int common = a;
  while (common >= 0 && !IsAncestorOrSelf(model, common, b)) common = model.nodes()[common].parent;
  return common;
}

bool DeepestFirst(const SweptContact& x, const SweptContact& y) {
  return x.contact.depth > y.contact.depth;
}

// The bounds of every channel of `node`: how fast a point at most
// `distance` from the node's joint can move per unit of the DOF, and how
// fast the channel turns. The node's last channel turns about an axis of
// its final frame, which its own turn leaves in place, so its points move
// only by their distance from that axis: at most off_axis[axis].
void AddChannels(const HandModel& model, int node, float distance, const float off_axis[3],
                 std::vector<TransitionSweeper::Reach>* out) {
  const int end = model.channel_begin(node + 1);
  for (int k = model.channel_begin(node); k < end; ++k) {
    const ChannelFactor& f = model.channel_factors()[k];
    const Channel& channel = model.channels()[k];
    const bool rotates = channel.kind == Channel::Kind::kRotate;
    const float turn = rotates ? std::fabs(f.factor) : 0.f;
    const float lever = k == end - 1 ? std::min(distance, off_axis[channel.axis]) : distance;
    out->push_back({f.dof, rotates ? turn * lever : std::fabs(f.factor), turn,
                    rotates ? turn * distance : std::fabs(f.factor)});
  }
}

// A vector's distance from each axis through the origin.
void OffAxis(Vec3 v, float out[3]) {
  out[0] = std::sqrt(v.y * v.y + v.z * v.z);
  out[1] = std::sqrt(v.x * v.x + v.z * v.z);
  out[2] = std::sqrt(v.x * v.x + v.y * v.y);
}

// The speed bounds of one capsule's points relative to `frame`: the
// channels between its node and the lowest common ancestor move it
// about their joints, and those between `frame` and that ancestor move the
// frame, which turns the capsule about their joints as seen from it.
std::vector<TransitionSweeper::Reach> CapsuleReach(const HandModel& model,
                                                   const CollisionCapsule& capsule, int frame) {
  const std::vector<HandNode>& nodes = model.nodes();
  const int common = LowestCommonAncestor(model, frame, capsule.node);
  std::vector<TransitionSweeper::Reach> reach;
  float distance = std::max(Length(capsule.a), Length(capsule.b));
  // How far the points can be from each axis of a node's final frame
  // through its joint: the capsule's ends' on its own node; on an ancestor,
  // the child's joint's plus the child's distance bound.
  float off_axis[3], off_a[3], off_b[3];
  OffAxis(capsule.a, off_a);
  OffAxis(capsule.b, off_b);
  for (int e = 0; e < 3; ++e) off_axis[e] = std::max(off_a[e], off_b[e]);
  for (int n = capsule.node; n != common && n >= 0; n = nodes[n].parent) {
    AddChannels(model, n, distance, off_axis, &reach);
    OffAxis(nodes[n].offset, off_axis);
    for (float& d : off_axis) d += distance;
    distance += Length(nodes[n].offset);
  }
  // `distance` now bounds the capsule's points from the common joint.
  for (int n = frame; n != common && n >= 0; n = nodes[n].parent) {
    float joint = 0;  // From the common joint to n's joint.
    for (int m = n; m != common && m >= 0; m = nodes[m].parent) {
      joint += Length(nodes[m].offset);
    }
    const float whole[3] = {distance + joint, distance + joint, distance + joint};
    AddChannels(model, n, distance + joint, whole, &reach);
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
// between the ends of `a` and `b`. Below a right angle |sin| grows with the
// angle, so it is the larger |sin(b - a)| of the two ends, from the ends'
// sines and cosines; rounded up by 1e-6 for their error (about 1e-7).
template <typename Spread>
float LargestSine(const Spread& a, const Spread& b) {
  const float widest =
      std::max(std::fabs(b.angle[0] - a.angle[0]), std::fabs(b.angle[1] - a.angle[1]));
  if (widest >= 1.5707963f) return 1.f;
  const float s0 = b.sin[0] * a.cos[0] - b.cos[0] * a.sin[0];
  const float s1 = b.sin[1] * a.cos[1] - b.cos[1] * a.sin[1];
  return std::min(1.f, std::max(std::fabs(s0), std::fabs(s1)) + 1e-6f);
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

// The least separation two capsules on two planar fingers A and B can have
// (see the top of transition_sweep.h): A's points from B's plane, and B's
// from A's, the better of the two. distance_ab: A's knuckle from B's plane;
// sine: of the planes' largest angle; spans: how far each capsule reaches
// from its knuckle.
inline float PlanesApart(float distance_ab, float distance_ba, float sine, float span_a,
                         float span_b, float radii) {
  return std::max(distance_ab - span_a * sine, distance_ba - span_b * sine) - radii;
}

// The first level of a path for pairs 0 .. count - 1: each pair's speed
// bound V_a + V_b, its score (close at the ends and fast: the likeliest to
// collide has the least) and whether it needs samples (neither the speed
// bound nor the planes clear it, and it is free at both ends). The arrays
// are TransitionSweeper's, each its own parameter: GCC vectorizes the loop
// only when it knows that none aliases another.
__attribute__((always_inline)) inline void FirstLevelLoop(
    int count, float* __restrict speed, float* __restrict score, int* __restrict kept,
    const float* __restrict g0s, const float* __restrict g1s, const int* __restrict reach_a,
    const int* __restrict reach_b, const float* __restrict reach_speed,
    const int* __restrict gap_ab, const int* __restrict gap_ba,
    const float* __restrict gap_distance, const float* __restrict gap_sine,
    const float* __restrict span_a, const float* __restrict span_b, const float* __restrict radii,
    float tolerance) {
  for (int p = 0; p < count; ++p) {
    const float g0 = g0s[p], g1 = g1s[p];
    const float v = reach_speed[reach_a[p]] + reach_speed[reach_b[p]];
    const float plane = PlanesApart(gap_distance[gap_ab[p]], gap_distance[gap_ba[p]],
                                    gap_sine[gap_ab[p]], span_a[p], span_b[p], radii[p]);
    speed[p] = v;
    score[p] = g0 + g1 - 0.5f * v;
    kept[p] = static_cast<int>(NeedsRefinement(g0, g1, 1, v, tolerance)) &
              static_cast<int>(plane < -tolerance) &
              static_cast<int>(std::min(g0, g1) >= -tolerance);
  }
}
// Its two instruction sets' copies (cpu_dispatch.h).
template <typename... Args>
void FirstLevelPortable(Args... args) {
  FirstLevelLoop(args...);
}
template <typename... Args>
DACTYL_AVX2_TARGET void FirstLevelAvx2(Args... args) {
  FirstLevelLoop(args...);
}

}  // namespace

TransitionSweeper::TransitionSweeper(const HandModel& model, const CollisionModel& collisions)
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
  const int n = static_cast<int>(fingers_.size());
  const int no_planes = n * n;  // Its bound is -infinity.
  // The capsules fixed in the palm, whose axes' distance from a finger's
  // plane bounds their separation from all of that finger.
  std::vector<int> palm_index(collisions.capsules().size(), -1);
  for (size_t c = 0; c < collisions.capsules().size(); ++c) {
    const CollisionCapsule& capsule = collisions.capsules()[c];
    if (capsule.node != frame || n == 0) continue;
    palm_index[c] = static_cast<int>(palm_capsules_.size());
    palm_capsules_.push_back({capsule.a.x, capsule.a.y, capsule.b.x, capsule.b.y});
  }
  // Gaps: two fingers', "no planes", then each palm capsule's from each
  // finger's plane.
  palm_gaps_ = no_planes + 1;
  const size_t gaps = palm_gaps_ + palm_capsules_.size() * n;
  gap_distance_.assign(gaps, 0.f);
  gap_sine_.assign(gaps, 0.f);  // 0 for the palm's: its capsules span nothing.
  gap_distance_[no_planes] = -std::numeric_limits<float>::infinity();
  for (const auto& [ca, cb] : collisions.pairs()) {
    int common =
        LowestCommonAncestor(model, collisions.capsules()[ca].node, collisions.capsules()[cb].node);
    if (common < 0) common = frame;
    pair_.reach_a.push_back(reach_index(ca, common));
    pair_.reach_b.push_back(reach_index(cb, common));
    const int fa = capsule_finger_[ca], fb = capsule_finger_[cb];
    const bool planar = fa >= 0 && fb >= 0 && fa != fb;
    const int pa = palm_index[ca], pb = palm_index[cb];
    int gap_ab = planar ? fa * n + fb : no_planes;
    int gap_ba = planar ? fb * n + fa : no_planes;
    if (pa >= 0 && fb >= 0) gap_ab = palm_gaps_ + pa * n + fb;  // Its span is 0.
    if (pb >= 0 && fa >= 0) gap_ba = palm_gaps_ + pb * n + fa;
    pair_.gap_ab.push_back(gap_ab);
    pair_.gap_ba.push_back(gap_ba);
    pair_.span_a.push_back(capsule_span_[ca]);
    pair_.span_b.push_back(capsule_span_[cb]);
    pair_.radii.push_back(collisions.capsules()[ca].radius + collisions.capsules()[cb].radius);
  }
  reach_speed_.resize(reach_.size());
  reach_accel_.resize(reach_.size());
  spreads_.resize(fingers_.size());
  // Both ends of each finger, rounded up to four for SinCos.
  const size_t ends = (2 * fingers_.size() + 3) / 4 * 4;
  spread_angle_.assign(ends, 0.f);
  spread_sin_.assign(ends, 0.f);
  spread_cos_.assign(ends, 0.f);
  pair_count_ = collisions.pair_count();
  pair_speed_.resize(pair_count_);
  pair_score_.resize(pair_count_);
  pair_kept_.resize(pair_count_);
  pair_index_.resize(pair_count_);
}

void TransitionSweeper::SetReach(const Phase& a, const Phase& b) {
  for (size_t r = 0; r < reach_.size(); ++r) {
    float v = 0, w = 0, whole = 0;
    for (const Reach& c : reach_[r]) {
      const float move = std::fabs(b[c.dof] - a[c.dof]);
      v += move * c.speed;
      w += move * c.turn;
      whole += move * c.whole;
    }
    reach_speed_[r] = v;
    reach_accel_[r] = w * (2 * whole + v);
  }
}

TransitionSweeper::PairMotion TransitionSweeper::Motion(int pair, const Phase& a, const Phase& b) {
  SetReach(a, b);
  const int ra = pair_.reach_a[pair], rb = pair_.reach_b[pair];
  return {reach_speed_[ra] + reach_speed_[rb], reach_accel_[ra] + reach_accel_[rb]};
}

void TransitionSweeper::SetSpreads(const Phase& a, const Phase& b) {
  const size_t n = fingers_.size();
  // Both ends' angles, their sines and cosines four at a time.
  float* angle = spread_angle_.data();
  float* sine = spread_sin_.data();
  float* cosine = spread_cos_.data();
  for (size_t f = 0; f < n; ++f) {
    angle[2 * f] = a[fingers_[f].dof] * fingers_[f].factor;
    angle[2 * f + 1] = b[fingers_[f].dof] * fingers_[f].factor;
  }
  internal::SinCos(angle, sine, cosine, static_cast<int>(2 * n));
  for (size_t f = 0; f < n; ++f) {
    Spread& s = spreads_[f];
    for (int e = 0; e < 2; ++e) {
      s.angle[e] = angle[2 * f + e];
      s.sin[e] = sine[2 * f + e];
      s.cos[e] = cosine[2 * f + e];
    }
  }
  // Once a path for every two fingers, not once a capsule pair.
  for (size_t f = 0; f < n; ++f) {
    for (size_t g = 0; g < n; ++g) {
      if (f == g) continue;
      const Spread& sf = spreads_[f];
      const Spread& sg = spreads_[g];
      gap_distance_[f * n + g] =
          LeastDistance(fingers_[f].x, fingers_[f].y, fingers_[g].x, fingers_[g].y, sg);
      gap_sine_[f * n + g] = LargestSine(sf, sg);
    }
  }
  // A palm capsule's axis from a finger's plane: the nearer of its ends'
  // least distances (LeastDistance: 0 when the plane crosses an end), or 0
  // when the ends lie on two sides (the axis crosses the plane).
  float* palm_gap = gap_distance_.data() + palm_gaps_;
  for (size_t p = 0; p < palm_capsules_.size(); ++p) {
    const PalmCapsule& c = palm_capsules_[p];
    for (size_t f = 0; f < n; ++f) {
      const PlanarFinger& finger = fingers_[f];
      const Spread& s = spreads_[f];
      const float side_a = (c.ax - finger.x) * s.cos[0] + (c.ay - finger.y) * s.sin[0];
      const float side_b = (c.bx - finger.x) * s.cos[0] + (c.by - finger.y) * s.sin[0];
      const float least = std::min(LeastDistance(c.ax, c.ay, finger.x, finger.y, s),
                                   LeastDistance(c.bx, c.by, finger.x, finger.y, s));
      palm_gap[p * n + f] = (side_a > 0) == (side_b > 0) ? least : 0.f;
    }
  }
}

float TransitionSweeper::PlaneBound(int pair, const Phase& a, const Phase& b) {
  SetSpreads(a, b);
  const int ab = pair_.gap_ab[pair], ba = pair_.gap_ba[pair];
  return PlanesApart(gap_distance_[ab], gap_distance_[ba], gap_sine_[ab], pair_.span_a[pair],
                     pair_.span_b[pair], pair_.radii[pair]);
}

void TransitionSweeper::Record(int path, int pair, float separation, float s, float tolerance) {
  float& deepest = deepest_[static_cast<size_t>(path) * pair_count_ + pair];
  if (separation < -tolerance && separation < deepest) {
    if (deepest == 0) found_.push_back({path, pair});
    deepest = separation;
    deepest_at_[static_cast<size_t>(path) * pair_count_ + pair] = s;
    path_found_[path] = 1;
  }
}

SweepEnd TransitionSweeper::Prepare(const Phase& pose) {
  return std::move(Prepare(std::vector<Phase>{pose}).front());
}

std::vector<SweepEnd> TransitionSweeper::Prepare(const std::vector<Phase>& poses) {
  const int count = static_cast<int>(poses.size());
  poses_.Resize(count);
  for (int i = 0; i < count; ++i) poses_.Set(i, poses[i]);
  capsules_.Compute(*model_, poses_);
  poses_evaluated_ += count;
  const size_t stride = capsules_.stride();
  separations_.resize(pair_count_ * stride);
  capsules_.PairSeparations(separations_.data());
  std::vector<SweepEnd> ends(count);
  for (int i = 0; i < count; ++i) {
    ends[i].pose = poses[i];
    ends[i].least = std::numeric_limits<float>::infinity();
    ends[i].separations.resize(pair_count_);
    for (int p = 0; p < pair_count_; ++p) {
      ends[i].separations[p] = separations_[p * stride + i];
      ends[i].least = std::min(ends[i].least, ends[i].separations[p]);
    }
  }
  return ends;
}

void TransitionSweeper::Sweep(const SweepEnd& from, const SweepEnd& to, float tolerance,
                              std::vector<SweptContact>* out) {
  one_path_.assign(1, {&from, &to});
  SweepMany(one_path_, tolerance, &one_result_);
  std::swap(*out, one_result_[0]);
}

void TransitionSweeper::SetItem(Item* item, int interval, int pair, float g0, float g1, float speed,
                                float accel) {
  item->interval = interval;
  item->pair = pair;
  item->g0 = g0;
  item->g1 = g1;
  item->speed = speed;
  item->accel = accel;
}

void TransitionSweeper::HandOn(int* child, const Interval& span, const Item& item, float g0,
                               float g1, size_t* next) {
  if (*child < 0) {
    *child = static_cast<int>(next_intervals_.size());
    next_intervals_.push_back(span);
  }
  SetItem(&next_items_[(*next)++], *child, item.pair, g0, g1, item.speed, item.accel);
}

void TransitionSweeper::StartPaths(const Path* paths, size_t n, float tolerance) {
  deepest_.assign(n * pair_count_, 0.f);
  deepest_at_.resize(n * pair_count_);
  path_found_.assign(n, 0);
  found_.clear();
  intervals_.clear();
  // Items written field by field into room made first: a pushed brace
  // initializer goes through the stack, and reading it back whole stalls.
  if (items_.size() < n * pair_count_) items_.resize(n * pair_count_);
  size_t count = 0;
  for (size_t path = 0; path < n; ++path) {
    const Phase& a = paths[path].from->pose;
    const Phase& b = paths[path].to->pose;
    SetReach(a, b);
    SetSpreads(a, b);
    const int p_index = static_cast<int>(path);
    const SweepEnd& from = *paths[path].from;
    const SweepEnd& to = *paths[path].to;
    if (std::min(from.least, to.least) < -tolerance) {  // Collides at an end already.
      for (int p = 0; p < pair_count_; ++p) {
        Record(p_index, p, from.separations[p], 0, tolerance);
        Record(p_index, p, to.separations[p], 1, tolerance);
      }
    }
    const size_t first_item = count;
    size_t probe = 0;
    count = KeepPairs(from.separations.data(), to.separations.data(), tolerance,
                      static_cast<int>(intervals_.size()), items_.data() + first_item, &probe) +
            first_item;
    probe += first_item;
    if (first_only_ && path_found_[path]) count = first_item;
    if (first_only_ && count > first_item) std::swap(items_[first_item], items_[probe]);
    if (count > first_item) intervals_.push_back({p_index, 0.f, 1.f});
  }
  item_count_ = count;
}

size_t TransitionSweeper::KeepPairs(const float* __restrict g0s, const float* __restrict g1s,
                                    float tolerance, int interval, Item* __restrict items,
                                    size_t* probe) {
  float* speed = pair_speed_.data();
  float* score = pair_score_.data();
  int* kept = pair_kept_.data();
  const auto arguments = std::make_tuple(
      pair_count_, speed, score, kept, g0s, g1s, pair_.reach_a.data(), pair_.reach_b.data(),
      reach_speed_.data(), pair_.gap_ab.data(), pair_.gap_ba.data(), gap_distance_.data(),
      gap_sine_.data(), pair_.span_a.data(), pair_.span_b.data(), pair_.radii.data(), tolerance);
  if (!portable_ && internal::CpuHasAvx2()) {
    std::apply([](auto... a) { FirstLevelAvx2(a...); }, arguments);
  } else {
    std::apply([](auto... a) { FirstLevelPortable(a...); }, arguments);
  }
  // The kept pairs' indices without branches (whether a pair is kept is
  // close to a coin toss): every index is written, and counted when kept.
  int* index = pair_index_.data();
  size_t count = 0;
  for (int p = 0; p < pair_count_; ++p) {
    index[count] = p;
    count += kept[p];
  }
  size_t best = 0;
  float probe_score = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < count; ++i) {
    const int p = index[i];
    const float accel = reach_accel_[pair_.reach_a[p]] + reach_accel_[pair_.reach_b[p]];
    SetItem(&items[i], interval, p, g0s[p], g1s[p], speed[p], accel);
    const bool better = score[p] < probe_score;
    probe_score = better ? score[p] : probe_score;
    best = better ? i : best;
  }
  *probe = best;
  return count;
}

void TransitionSweeper::SweepEighths(const Path* paths, float tolerance) {
  constexpr int kLanes = kBatchLanes;  // Lane k holds f = (k + 1) / 8; the last is spare.
  static_assert(kLanes == 8, "the eighths fill one vector");
  const std::vector<std::pair<int, int>>& pairs = collisions_->pairs();
  const int interval_count = static_cast<int>(intervals_.size());
  poses_.Resize(interval_count * kLanes);
  alignas(32) static constexpr float kEighths[kLanes] = {1 / 8.f, 2 / 8.f, 3 / 8.f, 4 / 8.f,
                                                         5 / 8.f, 6 / 8.f, 7 / 8.f, 4 / 8.f};
  // The least of a block test's eight lanes (the early stop) must be that
  // of the seven recorded.
  static_assert(kEighths[7] == kEighths[3], "the spare lane repeats the midpoint");
  for (int i = 0; i < interval_count; ++i) {
    const Path& path = paths[intervals_[i].path];
    poses_.SetLerpBlock(i, path.from->pose, path.to->pose, kEighths);
  }
  capsules_.Compute(*model_, poses_);
  poses_evaluated_ += interval_count * 7;
  const size_t item_count = item_count_;
  // Path by path (an interval each, its items together): the block tests,
  // then each point recorded and the eighths that every enclosing interval
  // (the whole path, its half, its quarter) left uncleared made the next
  // level's intervals and items. When the first contact is enough, a
  // path's tests stop at the first pair that finds one (StartPaths put the
  // likeliest first), and what the path had already handed on is taken
  // back.
  const float stop_below = first_only_ ? -tolerance : -std::numeric_limits<float>::infinity();
  block_tests_.resize(pair_count_);
  eighths_.resize(static_cast<size_t>(pair_count_) * kLanes);
  least_.resize(pair_count_);
  next_intervals_.clear();
  size_t next = 0;
  for (size_t begin = 0, end = 0; begin < item_count; begin = end) {
    const int interval = items_[begin].interval;
    while (end < item_count && items_[end].interval == interval) ++end;
    const int count = static_cast<int>(end - begin);
    for (int j = 0; j < count; ++j) {
      const auto [ca, cb] = pairs[items_[begin + j].pair];
      block_tests_[j] = {interval, ca, cb};
    }
    const int done = capsules_.BlockSeparations(block_tests_.data(), count, eighths_.data(),
                                                least_.data(), stop_below);
    const Interval span = intervals_[interval];
    const size_t next_before = next, intervals_before = next_intervals_.size();
    // Room for every eighth of every pair tested (most of it unused: a
    // whole level's worth would be zero-filled for nothing).
    const size_t room = next + static_cast<size_t>(done) * 8;
    if (next_items_.size() < room) next_items_.resize(std::max(room, 2 * next_items_.size()));
    int child[8] = {-1, -1, -1, -1, -1, -1, -1, -1};  // Next-level interval of each eighth.
    for (int j = 0; j < done; ++j) {
      const Item& item = items_[begin + j];
      const float* inner = &eighths_[static_cast<size_t>(j) * kLanes];  // At 1/8 ... 7/8.
      if (trace_ != nullptr) {
        for (int k = 1; k < 8; ++k) trace_->push_back({k / 8.f, item.pair});
      }
      if (least_[j] < -tolerance) {  // A contact: no refinement for this pair.
        for (int k = 1; k < 8; ++k) Record(span.path, item.pair, inner[k - 1], k / 8.f, tolerance);
        continue;
      }
      const unsigned leaves = RefinedEighths(inner, item.g0, item.g1, item.speed, tolerance);
      for (unsigned bits = leaves; bits != 0; bits &= bits - 1) {  // Each set bit.
        const int k = __builtin_ctz(bits);
        HandOn(&child[k], {span.path, k / 8.f, (k + 1) / 8.f}, item,
               k == 0 ? item.g0 : inner[k - 1], k == 7 ? item.g1 : inner[k], &next);
      }
    }
    if (first_only_ && path_found_[span.path]) {  // Nothing more to prove.
      next = next_before;
      next_intervals_.resize(intervals_before);
    }
  }
  std::swap(intervals_, next_intervals_);
  std::swap(items_, next_items_);
  item_count_ = next;
}

bool TransitionSweeper::SweepMany(const std::vector<Path>& paths, float tolerance,
                                  std::vector<std::vector<SweptContact>>* out,
                                  const ProgressHook& progress) {
  out->resize(paths.size());
  if (path_trace_ != nullptr) {
    for (const Path& p : paths) path_trace_->emplace_back(p.from->pose, p.to->pose);
  }
  const int64_t total = static_cast<int64_t>(paths.size());
  if (!ReportProgress(progress, 0, total)) return false;
  // In chunks: full batches, and buffers small enough to stay allocated
  // and in cache from one chunk to the next.
  constexpr size_t kChunk = 16;
  for (size_t begin = 0; begin < paths.size(); begin += kChunk) {
    const size_t n = std::min(kChunk, paths.size() - begin);
    SweepChunk(paths.data() + begin, n, tolerance, out->data() + begin);
    if (!ReportProgress(progress, static_cast<int64_t>(begin + n), total)) return false;
  }
  return true;
}

void TransitionSweeper::SweepChunk(const Path* paths, size_t n, float tolerance,
                                   std::vector<SweptContact>* out) {
  const std::vector<std::pair<int, int>>& pairs = collisions_->pairs();
  StartPaths(paths, n, tolerance);
  if (item_count_ > 0) SweepEighths(paths, tolerance);
  // Level by level: the midpoints of every interval some pair of some path
  // still needs, computed together.
  while (item_count_ > 0) {
    const int interval_count = static_cast<int>(intervals_.size());
    poses_.Resize(interval_count);
    for (int i = 0; i < interval_count; ++i) {
      const Interval& span = intervals_[i];
      poses_.SetLerp(i, paths[span.path].from->pose, paths[span.path].to->pose,
                     (span.s0 + span.s1) * 0.5f);
    }
    capsules_.Compute(*model_, poses_);
    poses_evaluated_ += interval_count;
    const size_t item_count = item_count_;
    if (tests_.size() < item_count) tests_.resize(item_count);
    for (size_t i = 0; i < item_count; ++i) {
      const auto [ca, cb] = pairs[items_[i].pair];
      tests_[i] = {items_[i].interval, ca, cb};
    }
    if (midpoint_separations_.size() < item_count) midpoint_separations_.resize(item_count);
    capsules_.Separations(tests_.data(), static_cast<int>(item_count),
                          midpoint_separations_.data());
    // Record each midpoint and hand on the halves that still need
    // refinement, their intervals made when first needed. A level's items
    // come path by path (each level hands them on in order), so when the
    // first contact is enough, what a path that finds one had handed on is
    // taken back, and it hands on nothing more.
    child_.assign(static_cast<size_t>(interval_count) * 2, -1);
    next_intervals_.clear();
    if (next_items_.size() < item_count * 2) next_items_.resize(item_count * 2);
    size_t next = 0;
    int path = -1;
    size_t path_next = 0, path_intervals = 0;  // Where the path's hand-on began.
    for (size_t i = 0; i < item_count; ++i) {
      const Item& item = items_[i];
      const Interval& span = intervals_[item.interval];
      if (span.path != path) {
        path = span.path;
        path_next = next;
        path_intervals = next_intervals_.size();
      }
      const size_t slot = static_cast<size_t>(path) * pair_count_ + item.pair;
      if (deepest_[slot] < 0) continue;  // Found colliding meanwhile.
      const bool found_before = path_found_[path];
      const float gm = midpoint_separations_[i];
      const float mid = (span.s0 + span.s1) * 0.5f;
      Record(path, item.pair, gm, mid, tolerance);
      if (trace_ != nullptr) trace_->push_back({mid, item.pair});
      if (first_only_ && path_found_[path]) {
        if (!found_before) {
          next = path_next;
          next_intervals_.resize(path_intervals);
        }
        continue;
      }
      if (deepest_[slot] < 0) continue;
      const float h = mid - span.s0;
      const float radii = pair_.radii[item.pair];
      if (NeedsRefinement(item.g0, gm, h, item.speed, item.accel, radii, tolerance)) {
        HandOn(&child_[2 * item.interval], {path, span.s0, mid}, item, item.g0, gm, &next);
      }
      if (NeedsRefinement(gm, item.g1, h, item.speed, item.accel, radii, tolerance)) {
        HandOn(&child_[2 * item.interval + 1], {path, mid, span.s1}, item, gm, item.g1, &next);
      }
    }
    std::swap(intervals_, next_intervals_);
    std::swap(items_, next_items_);
    item_count_ = next;
  }

  for (size_t path = 0; path < n; ++path) out[path].clear();
  for (const auto& [path, pair] : found_) {
    const size_t slot = static_cast<size_t>(path) * pair_count_ + pair;
    out[path].push_back(
        {{pairs[pair].first, pairs[pair].second, -deepest_[slot]}, deepest_at_[slot]});
  }
  for (size_t path = 0; path < n; ++path) {
    std::sort(out[path].begin(), out[path].end(), DeepestFirst);
  }
}

std::vector<SweptContact> SweepTimeline(const CollisionModel& collisions, const HandModel& model,
                                        const Timeline& timeline, float start, float end,
                                        float tolerance) {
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
  std::sort(deepest.begin(), deepest.end(), DeepestFirst);
  return deepest;
}

}  // namespace dactyl
