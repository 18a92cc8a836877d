// SPDX-License-Identifier: MIT
#include "batch_kinematics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "cpu_dispatch.h"
#include "dactyl/model/forward_kinematics.h"
#include "model/fast_trig.h"

namespace dactyl {
namespace {

using internal::V8;

// Every helper that takes or returns eight-lane vectors is always inlined:
// the kernels are compiled for two instruction sets (RunBlocks), and GCC
// passes 32-byte vectors differently with and without AVX, so an AVX2
// kernel calling a baseline copy of a helper (as an unoptimized build
// does) hands it garbage.
//
// A 3-vector of eight lanes: one component of eight poses per register.
struct V3 {
  V8 x, y, z;
};
__attribute__((always_inline)) inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
__attribute__((always_inline)) inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
__attribute__((always_inline)) inline V3 operator*(V3 a, V8 s) {
  return {a.x * s, a.y * s, a.z * s};
}
__attribute__((always_inline)) inline V3 operator*(V3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
__attribute__((always_inline)) inline V8 Dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
__attribute__((always_inline)) inline V3 Cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

__attribute__((always_inline)) inline V8 Load(const float* p) {
  V8 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
__attribute__((always_inline)) inline void Store(float* p, V8 v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// A node's frame for eight poses, as twelve separate registers: the
// rotation's columns x, y, z and the translation t, component by component.
// (Kept out of structs and arrays: GCC copies aggregates of vectors through
// general registers.)
// u, v = u * c + v * s, v * c - u * s: a rotation in the plane of u and v.
__attribute__((always_inline)) inline void Turn(V8& ux, V8& uy, V8& uz, V8& vx, V8& vy, V8& vz,
                                                V8 s, V8 c) {
  const V8 nx = ux * c + vx * s, ny = uy * c + vy * s, nz = uz * c + vz * s;
  vx = vx * c - ux * s;
  vy = vy * c - uy * s;
  vz = vz * c - uz * s;
  ux = nx;
  uy = ny;
  uz = nz;
}

// FK of one block of poses into `frames` (node by node, 12 components of
// eight lanes a node), but only the nodes whose bit is set in `stored`:
// it must hold every node that a child not right after it starts from
// (ReloadedFrames), since the kernel reads those back. `sink(node, x, y,
// z, t)` is called with every node's frame (its columns and translation),
// in parent-before-child order. The same steps as the one-pose kernel
// (forward_kinematics.cpp), on eight lanes.
template <typename Sink>
__attribute__((always_inline)) inline void BlockKernel(const HandModel& model,
                                                       const PoseBatch& poses, int block,
                                                       float* __restrict frames, uint64_t stored,
                                                       Sink& sink) {
  const Channel* channels = model.channels().data();
  const ChannelFactor* factors = model.channel_factors().data();
  const int channel_count = model.channel_count();
  V8 value[kMaxChannels], sin_v[kMaxChannels], cos_v[kMaxChannels];
  // Joint angles stay within +-pi (the DOF limits), where the shorter
  // sine and cosine serve; a block with a larger one takes the general.
  V8 largest{};
  for (int k = 0; k < channel_count; ++k) {
    value[k] = Load(poses.dof(block, factors[k].dof)) * factors[k].factor;
    const V8 size = value[k] < V8{} ? -value[k] : value[k];
    largest = size > largest ? size : largest;
  }
  bool within_pi = true;
  for (int l = 0; l < kBatchLanes; ++l) within_pi &= largest[l] <= 3.14159f;
  if (within_pi) {
    for (int k = 0; k < channel_count; ++k) {
      internal::SinCosWithinPi(value[k], &sin_v[k], &cos_v[k]);
    }
  } else {
    for (int k = 0; k < channel_count; ++k) {
      internal::SinCos8(value[k], &sin_v[k], &cos_v[k]);
    }
  }
  const std::vector<HandNode>& nodes = model.nodes();
  // The registers keep the last node's frame: a child that follows its
  // parent (a finger's chain) starts from them without reloading.
  V8 xx{}, xy{}, xz{}, yx{}, yy{}, yz{}, zx{}, zy{}, zz{}, tx{}, ty{}, tz{};
  for (int i = 0; i < model.node_count(); ++i) {
    const HandNode& node = nodes[i];
    const int begin = model.channel_begin(i);
    if (node.parent < 0) {
      const V8 zero{}, one = zero + 1;
      xx = one, xy = zero, xz = zero;
      yx = zero, yy = one, yz = zero;
      zx = zero, zy = zero, zz = one;
      tx = zero + node.offset.x, ty = zero + node.offset.y, tz = zero + node.offset.z;
    } else if (node.parent != i - 1) {
      const float* p = frames + node.parent * 12 * kBatchLanes;
      xx = Load(p + 0 * kBatchLanes), xy = Load(p + 1 * kBatchLanes);
      xz = Load(p + 2 * kBatchLanes), yx = Load(p + 3 * kBatchLanes);
      yy = Load(p + 4 * kBatchLanes), yz = Load(p + 5 * kBatchLanes);
      zx = Load(p + 6 * kBatchLanes), zy = Load(p + 7 * kBatchLanes);
      zz = Load(p + 8 * kBatchLanes), tx = Load(p + 9 * kBatchLanes);
      ty = Load(p + 10 * kBatchLanes), tz = Load(p + 11 * kBatchLanes);
    }
    const HandModel::JointShape shape = model.joint_shape(i);
    const Vec3 o = node.offset;
    if (node.parent >= 0 && shape == HandModel::JointShape::kHinge) {
      tx += yx * o.y, ty += yy * o.y, tz += yz * o.y;  // o.x = o.z = 0.
    } else if (node.parent >= 0) {
      tx += xx * o.x + yx * o.y + zx * o.z;
      ty += xy * o.x + yy * o.y + zy * o.z;
      tz += xz * o.x + yz * o.y + zz * o.z;
    }
    if (shape == HandModel::JointShape::kHinge) {
      Turn(yx, yy, yz, zx, zy, zz, sin_v[begin], cos_v[begin]);
    } else if (shape == HandModel::JointShape::kKnuckle) {
      Turn(xx, xy, xz, yx, yy, yz, sin_v[begin], cos_v[begin]);
      Turn(yx, yy, yz, zx, zy, zz, sin_v[begin + 1], cos_v[begin + 1]);
    } else {
      if (node.has_rest) {
        const Transform& r = node.rest;
        const V8 nxx = xx * r.x.x + yx * r.x.y + zx * r.x.z;
        const V8 nxy = xy * r.x.x + yy * r.x.y + zy * r.x.z;
        const V8 nxz = xz * r.x.x + yz * r.x.y + zz * r.x.z;
        const V8 nyx = xx * r.y.x + yx * r.y.y + zx * r.y.z;
        const V8 nyy = xy * r.y.x + yy * r.y.y + zy * r.y.z;
        const V8 nyz = xz * r.y.x + yz * r.y.y + zz * r.y.z;
        const V8 nzx = xx * r.z.x + yx * r.z.y + zx * r.z.z;
        const V8 nzy = xy * r.z.x + yy * r.z.y + zy * r.z.z;
        const V8 nzz = xz * r.z.x + yz * r.z.y + zz * r.z.z;
        xx = nxx, xy = nxy, xz = nxz;
        yx = nyx, yy = nyy, yz = nyz;
        zx = nzx, zy = nzy, zz = nzz;
      }
      const int end = model.channel_begin(i + 1);
      for (int k = begin; k < end; ++k) {
        const Channel& ch = channels[k];
        if (ch.kind == Channel::Kind::kRotate) {
          switch (ch.axis) {
            case 0:
              Turn(yx, yy, yz, zx, zy, zz, sin_v[k], cos_v[k]);
              break;
            case 1:
              Turn(zx, zy, zz, xx, xy, xz, sin_v[k], cos_v[k]);
              break;
            default:
              Turn(xx, xy, xz, yx, yy, yz, sin_v[k], cos_v[k]);
              break;
          }
        } else if (ch.axis == 0) {
          tx += xx * value[k], ty += xy * value[k], tz += xz * value[k];
        } else if (ch.axis == 1) {
          tx += yx * value[k], ty += yy * value[k], tz += yz * value[k];
        } else {
          tx += zx * value[k], ty += zy * value[k], tz += zz * value[k];
        }
      }
    }
    if (stored >> i & 1) {
      float* out = frames + i * 12 * kBatchLanes;
      Store(out + 0 * kBatchLanes, xx), Store(out + 1 * kBatchLanes, xy);
      Store(out + 2 * kBatchLanes, xz), Store(out + 3 * kBatchLanes, yx);
      Store(out + 4 * kBatchLanes, yy), Store(out + 5 * kBatchLanes, yz);
      Store(out + 6 * kBatchLanes, zx), Store(out + 7 * kBatchLanes, zy);
      Store(out + 8 * kBatchLanes, zz), Store(out + 9 * kBatchLanes, tx);
      Store(out + 10 * kBatchLanes, ty), Store(out + 11 * kBatchLanes, tz);
    }
    sink(i, V3{xx, xy, xz}, V3{yx, yy, yz}, V3{zx, zy, zz}, V3{tx, ty, tz});
  }
}

// The nodes whose frames a later node starts from (a child that does not
// follow its parent directly: the registers then hold another node's).
uint64_t ReloadedFrames(const HandModel& model) {
  uint64_t reloaded = 0;
  for (int i = 0; i < model.node_count(); ++i) {
    const int parent = model.nodes()[i].parent;
    if (parent >= 0 && parent != i - 1) reloaded |= uint64_t{1} << parent;
  }
  return reloaded;
}

__attribute__((always_inline)) inline V3 LoadEnd(const float* p) {
  return {Load(p), Load(p + kBatchLanes), Load(p + 2 * kBatchLanes)};
}

// For FK alone: the frames are the result.
struct NoSink {
  __attribute__((always_inline)) void operator()(int, V3, V3, V3, V3) {}
};

// Writes the ends of the capsules of each node (capsules are stored node by
// node, in node order).
struct CapsuleSink {
  const CollisionCapsule* capsule;
  const CollisionCapsule* capsule_end;
  float* out;
  __attribute__((always_inline)) void operator()(int node, V3 x, V3 y, V3 z, V3 t) {
    for (; capsule != capsule_end && capsule->node == node; ++capsule) {
      const V3 a = x * capsule->a.x + y * capsule->a.y + z * capsule->a.z + t;
      const V3 b = x * capsule->b.x + y * capsule->b.y + z * capsule->b.z + t;
      Store(out + 0 * kBatchLanes, a.x);
      Store(out + 1 * kBatchLanes, a.y);
      Store(out + 2 * kBatchLanes, a.z);
      Store(out + 3 * kBatchLanes, b.x);
      Store(out + 4 * kBatchLanes, b.y);
      Store(out + 5 * kBatchLanes, b.z);
      out += 6 * kBatchLanes;
    }
  }
};

__attribute__((always_inline)) inline V8 Clamp01(V8 v) {
  const V8 zero{}, one = zero + 1;
  v = v < zero ? zero : v;
  return v > one ? one : v;
}

// The squared lengths of two segments (at least kTinySquared) and their
// reciprocals: for the capsules of a rigid hand, constants of the model.
constexpr float kTinySquared = 1e-12f;
struct Lengths {
  V8 a, e, inv_a, inv_e;
};

// Distance between segments p1-q1 and p2-q2, lane by lane, without
// branches: the closest point on the first for its clamped parameter, the
// second's clamped closest point to it, then the first's again (Ericson,
// Real-Time Collision Detection 5.1.9, with the clamping cases as selects).
__attribute__((always_inline)) inline V8 SegmentDistance(V3 p1, V3 q1, V3 p2, V3 q2,
                                                         const Lengths& l) {
  const V3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const V8 b = Dot(d1, d2), c = Dot(d1, r), f = Dot(d2, r);
  // a e - b^2 and b f - c e through cross products (see collision.cpp).
  const V3 n = Cross(d1, d2);
  const V8 denom = Dot(n, n);
  V8 s = denom > l.a * l.e * 1e-10f ? Clamp01(Dot(Cross(n, d2), r) / denom) : V8{};
  const V8 t = Clamp01((b * s + f) * l.inv_e);
  s = Clamp01((b * t - c) * l.inv_a);
  const V3 diff = r + d1 * s - d2 * t;
  V8 d2sum = Dot(diff, diff);
  for (int k = 0; k < kBatchLanes; ++k) d2sum[k] = std::sqrt(d2sum[k]);
  return d2sum;
}
__attribute__((always_inline)) inline V8 SegmentDistance(V3 p1, V3 q1, V3 p2, V3 q2) {
  const V8 tiny = V8{} + kTinySquared, one = V8{} + 1;
  V8 a = Dot(q1 - p1, q1 - p1), e = Dot(q2 - p2, q2 - p2);
  a = a < tiny ? tiny : a;
  e = e < tiny ? tiny : e;
  return SegmentDistance(p1, q1, p2, q2, {a, e, one / a, one / e});
}

// The least of the eight lanes (three halvings).
__attribute__((always_inline)) inline float LeastLane(V8 v) {
  auto min = [](V8 a, V8 b) __attribute__((always_inline)) { return a < b ? a : b; };
  v = min(v, __builtin_shufflevector(v, v, 4, 5, 6, 7, 0, 1, 2, 3));
  v = min(v, __builtin_shufflevector(v, v, 2, 3, 0, 1, 6, 7, 4, 5));
  v = min(v, __builtin_shufflevector(v, v, 1, 0, 3, 2, 5, 4, 7, 6));
  return v[0];
}

// Capsules a and b's squared lengths and reciprocals, in every lane.
__attribute__((always_inline)) inline Lengths PairLengths(const std::vector<float>& length2,
                                                          const std::vector<float>& inv_length2,
                                                          int a, int b) {
  return {V8{} + length2[a], V8{} + length2[b], V8{} + inv_length2[a], V8{} + inv_length2[b]};
}

// fn(0), fn(1), ... fn(count - 1); a fn that returns bool stops the loop
// by returning true. Returns how many ran.
template <typename Fn>
__attribute__((always_inline)) inline int Loop(Fn& fn, int count) {
  for (int b = 0; b < count; ++b) {
    if constexpr (std::is_void_v<decltype(fn(b))>) {
      fn(b);
    } else if (fn(b)) {
      return b + 1;
    }
  }
  return count;
}
// The two instruction sets' copies of each loop (cpu_dispatch.h).
template <typename Fn>
int PortableLoop(Fn& fn, int count) {
  return Loop(fn, count);
}
template <typename Fn>
DACTYL_AVX2_TARGET int Avx2Loop(Fn& fn, int count) {
  return Loop(fn, count);
}
template <typename Fn>
int RunBlocks(Fn& fn, int count, bool portable) {
  if (!portable && internal::CpuHasAvx2()) return Avx2Loop(fn, count);
  return PortableLoop(fn, count);
}

bool FitsKernel(const HandModel& model) {
  return model.node_count() > 0 && model.node_count() <= kMaxNodes &&
         model.channel_count() <= kMaxChannels;
}

}  // namespace

void PoseBatch::Resize(int count) {
  count_ = count;
  // Only the last block is cleared: its padding lanes become rest poses,
  // and every other pose is set before use.
  values_.resize(static_cast<size_t>(blocks()) * kDofCount * kBatchLanes);
  if (count > 0) {
    std::fill(values_.end() - kDofCount * kBatchLanes, values_.end(), 0.f);
  }
}

void PoseBatch::Set(int i, const Phase& phase) {
  assert(i >= 0 && i < count_);
  float* block = &values_[static_cast<size_t>(i / kBatchLanes) * kDofCount * kBatchLanes];
  for (int d = 0; d < kDofCount; ++d) {
    block[d * kBatchLanes + i % kBatchLanes] = phase.values[d];
  }
}

void PoseBatch::SetLerp(int i, const Phase& a, const Phase& b, float s) {
  assert(i >= 0 && i < count_);
  float* block = &values_[static_cast<size_t>(i / kBatchLanes) * kDofCount * kBatchLanes];
  for (int d = 0; d < kDofCount; ++d) {
    block[d * kBatchLanes + i % kBatchLanes] = a.values[d] + (b.values[d] - a.values[d]) * s;
  }
}

void PoseBatch::SetLerpBlock(int block, const Phase& a, const Phase& b, const float* s) {
  assert(block >= 0 && block < blocks());
  float* out = &values_[static_cast<size_t>(block) * kDofCount * kBatchLanes];
  const V8 fractions = Load(s);
  for (int d = 0; d < kDofCount; ++d) {
    Store(out + d * kBatchLanes, a.values[d] + (b.values[d] - a.values[d]) * fractions);
  }
}

Phase PoseBatch::Get(int i) const {
  assert(i >= 0 && i < count_);
  Phase phase;
  for (int d = 0; d < kDofCount; ++d) {
    phase.values[d] = dof(i / kBatchLanes, d)[i % kBatchLanes];
  }
  return phase;
}

Transform TransformBatch::Get(int pose, int node) const {
  assert(pose >= 0 && pose < count_ && node >= 0 && node < nodes_);
  const float* p =
      &values_[(static_cast<size_t>(pose / kBatchLanes) * nodes_ + node) * 12 * kBatchLanes] +
      pose % kBatchLanes;
  auto at = [&](int c) { return p[c * kBatchLanes]; };
  return {
      {at(0), at(1), at(2)}, {at(3), at(4), at(5)}, {at(6), at(7), at(8)}, {at(9), at(10), at(11)}};
}

bool ComputeForwardKinematicsBatch(const HandModel& model, const PoseBatch& poses,
                                   TransformBatch* out, bool portable) {
  if (!FitsKernel(model)) return false;
  out->count_ = poses.size();
  out->nodes_ = model.node_count();
  const size_t block_floats = static_cast<size_t>(out->nodes_) * 12 * kBatchLanes;
  out->values_.resize(poses.blocks() * block_floats);
  auto block = [&](int b) __attribute__((always_inline)) {
    NoSink sink;
    BlockKernel(model, poses, b, out->values_.data() + b * block_floats, ~uint64_t{0}, sink);
  };
  RunBlocks(block, poses.blocks(), portable);
  return true;
}

CapsuleBatch::CapsuleBatch(const CollisionModel& collisions) : collisions_(&collisions) {
  for (const CollisionCapsule& c : collisions.capsules()) {
    const float length2 = std::max(Dot(c.b - c.a, c.b - c.a), kTinySquared);
    length2_.push_back(length2);
    inv_length2_.push_back(1 / length2);
  }
}

void CapsuleBatch::Resize(int count) {
  count_ = count;
  const int blocks = (count + kBatchLanes - 1) / kBatchLanes;
  ends_.resize(static_cast<size_t>(blocks) * capsule_count() * 6 * kBatchLanes);
}

bool CapsuleBatch::Compute(const HandModel& model, const PoseBatch& poses, bool portable) {
  if (!FitsKernel(model)) return false;
  Resize(poses.size());
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  const uint64_t reloaded = ReloadedFrames(model);
  auto block = [&](int b) __attribute__((always_inline)) {
    CapsuleSink sink{capsules.data(), capsules.data() + capsules.size(),
                     ends_.data() + static_cast<size_t>(b) * capsules.size() * 6 * kBatchLanes};
    alignas(32) float frames[kMaxNodes * 12 * kBatchLanes];
    BlockKernel(model, poses, b, frames, reloaded, sink);
  };
  RunBlocks(block, poses.blocks(), portable || portable_);
  return true;
}

void CapsuleBatch::Compute(const TransformBatch& transforms) {
  Resize(transforms.size());
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  for (int i = 0; i < count_; ++i) {
    for (int c = 0; c < capsule_count(); ++c) {
      const Transform m = transforms.Get(i, capsules[c].node);
      const Vec3 ends[2] = {m.Apply(capsules[c].a), m.Apply(capsules[c].b)};
      float* p =
          &ends_[(static_cast<size_t>(i / kBatchLanes) * capsule_count() + c) * 6 * kBatchLanes] +
          i % kBatchLanes;
      for (int e = 0; e < 2; ++e) {
        p[(e * 3 + 0) * kBatchLanes] = ends[e].x;
        p[(e * 3 + 1) * kBatchLanes] = ends[e].y;
        p[(e * 3 + 2) * kBatchLanes] = ends[e].z;
      }
    }
  }
}

Vec3 CapsuleBatch::End(int pose, int capsule, int end) const {
  const float* p = Block(pose / kBatchLanes, capsule) + end * 3 * kBatchLanes + pose % kBatchLanes;
  return {p[0], p[kBatchLanes], p[2 * kBatchLanes]};
}

void CapsuleBatch::PairSeparations(float* separation) const {
  const std::pair<int, int>* pairs = collisions_->pairs().data();
  const int count = collisions_->pair_count();
  const int blocks = stride() / kBatchLanes;
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  auto pair = [&](int p) __attribute__((always_inline)) {
    const auto [a, b] = pairs[p];
    const float radii = capsules[a].radius + capsules[b].radius;
    const Lengths lengths = PairLengths(length2_, inv_length2_, a, b);
    for (int k = 0; k < blocks; ++k) {
      const float* pa = Block(k, a);
      const float* pb = Block(k, b);
      const V8 d = SegmentDistance(LoadEnd(pa), LoadEnd(pa + 3 * kBatchLanes), LoadEnd(pb),
                                   LoadEnd(pb + 3 * kBatchLanes), lengths);
      Store(separation + static_cast<size_t>(p) * stride() + k * kBatchLanes, d - radii);
    }
  };
  RunBlocks(pair, count, portable_);
}

void CapsuleBatch::Separations(const Test* tests, int count, float* out) const {
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  const int groups = (count + kBatchLanes - 1) / kBatchLanes;
  auto group = [&](int g) __attribute__((always_inline)) {
    // The ends of eight tests' capsules gathered into lanes, in registers
    // (through a local array, the vector loads would stall on the scalar
    // stores before them).
    const float* pa[kBatchLanes];
    const float* pb[kBatchLanes];
    int ca[kBatchLanes], cb[kBatchLanes];
    for (int l = 0; l < kBatchLanes; ++l) {
      const Test& t = tests[std::min(g * kBatchLanes + l, count - 1)];
      pa[l] = Block(t.pose / kBatchLanes, t.a) + t.pose % kBatchLanes;
      pb[l] = Block(t.pose / kBatchLanes, t.b) + t.pose % kBatchLanes;
      ca[l] = t.a;
      cb[l] = t.b;
    }
    auto lanes = [&](auto value) __attribute__((always_inline)) {
      return V8{value(0), value(1), value(2), value(3), value(4), value(5), value(6), value(7)};
    };
    auto end = [&](const float* const* p, int k) __attribute__((always_inline)) {
      return V3{lanes([&](int l) { return p[l][k * kBatchLanes]; }),
                lanes([&](int l) { return p[l][(k + 1) * kBatchLanes]; }),
                lanes([&](int l) { return p[l][(k + 2) * kBatchLanes]; })};
    };
    const Lengths lengths{lanes([&](int l) { return length2_[ca[l]]; }),
                          lanes([&](int l) { return length2_[cb[l]]; }),
                          lanes([&](int l) { return inv_length2_[ca[l]]; }),
                          lanes([&](int l) { return inv_length2_[cb[l]]; })};
    const V8 radii = lanes([&](int l) { return capsules[ca[l]].radius + capsules[cb[l]].radius; });
    const V8 d = SegmentDistance(end(pa, 0), end(pa, 3), end(pb, 0), end(pb, 3), lengths) - radii;
    const int n = std::min(kBatchLanes, count - g * kBatchLanes);
    if (n == kBatchLanes) {
      Store(out + g * kBatchLanes, d);
    } else {
      for (int l = 0; l < n; ++l) out[g * kBatchLanes + l] = d[l];
    }
  };
  RunBlocks(group, groups, portable_);
}

int CapsuleBatch::BlockSeparations(const BlockTest* tests, int count, float* out, float* least,
                                   float stop_below) const {
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  // Test i: its separations and their least stored; true when that is
  // below stop_below.
  auto test = [&](int i) __attribute__((always_inline)) {
    const BlockTest& t = tests[i];
    const float* pa = Block(t.block, t.a);
    const float* pb = Block(t.block, t.b);
    const V8 d = SegmentDistance(LoadEnd(pa), LoadEnd(pa + 3 * kBatchLanes), LoadEnd(pb),
                                 LoadEnd(pb + 3 * kBatchLanes),
                                 PairLengths(length2_, inv_length2_, t.a, t.b)) -
                 (capsules[t.a].radius + capsules[t.b].radius);
    Store(out + static_cast<size_t>(i) * kBatchLanes, d);
    const float m = LeastLane(d);
    if (least != nullptr) least[i] = m;
    return m < stop_below;
  };
  return RunBlocks(test, count, portable_);
}

void SegmentDistances(const Vec3* p1, const Vec3* q1, const Vec3* p2, const Vec3* q2, int count,
                      float* out) {
  for (int g = 0; g < count; g += kBatchLanes) {
    alignas(32) float ends[12][kBatchLanes];
    for (int l = 0; l < kBatchLanes; ++l) {
      const int i = std::min(g + l, count - 1);
      const Vec3 points[4] = {p1[i], q1[i], p2[i], q2[i]};
      for (int k = 0; k < 4; ++k) {
        ends[k * 3 + 0][l] = points[k].x;
        ends[k * 3 + 1][l] = points[k].y;
        ends[k * 3 + 2][l] = points[k].z;
      }
    }
    alignas(32) float result[kBatchLanes];
    Store(result,
          SegmentDistance(LoadEnd(ends[0]), LoadEnd(ends[3]), LoadEnd(ends[6]), LoadEnd(ends[9])));
    for (int l = 0; l < kBatchLanes && g + l < count; ++l) out[g + l] = result[l];
  }
}

float CapsuleBatch::Separation(int pose, int a, int b) const {
  const std::vector<CollisionCapsule>& capsules = collisions_->capsules();
  const float d2 =
      SegmentDistanceSquared(End(pose, a, 0), End(pose, a, 1), End(pose, b, 0), End(pose, b, 1));
  return std::sqrt(d2) - capsules[a].radius - capsules[b].radius;
}

}  // namespace dactyl
