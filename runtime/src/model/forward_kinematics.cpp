// SPDX-License-Identifier: MIT
#include "dactyl/model/forward_kinematics.h"

#include "cpu_dispatch.h"
#include "model/fast_trig.h"

static_assert(sizeof(dactyl::Transform) == 48 && sizeof(dactyl::Vec3) == 12,
              "FK stores Transform columns as packed floats");

namespace dactyl {
namespace {

// Four floats in one SSE register (GCC and Clang vector extension): a
// column of the transform, the fourth lane unused. Working in whole
// registers avoids the partial loads and stores that 12-byte Vec3 columns
// cost.
using internal::V4;

inline V4 Splat(float s) { return V4{s, s, s, s}; }
inline V4 Load(const Vec3& v) { return V4{v.x, v.y, v.z, 0}; }
inline Vec3 Store(V4 v) { return {v[0], v[1], v[2]}; }

struct Columns {
  V4 x, y, z;  // Rotation columns.
  V4 t;        // Translation.
};

// u, v = u * c + v * s, v * c - u * s: a rotation in the plane of u and v.
inline void Turn(V4& u, V4& v, float s, float c) {
  const V4 vs = Splat(s), vc = Splat(c);
  const V4 nu = u * vc + v * vs;
  v = v * vc - u * vs;
  u = nu;
}

// The rotation of `m` applied to direction d.
inline V4 RotateBy(const Columns& m, const Vec3& d) {
  return m.x * Splat(d.x) + m.y * Splat(d.y) + m.z * Splat(d.z);
}

// value[k] = phase[dof of k] * factor of k. Kept scalar: vectorizing this
// gather costs three times the instructions (GCC's attribute; clang takes
// the loop pragma and would warn of the attribute).
#if defined(__clang__)
#define DACTYL_SCALAR_LOOP _Pragma("clang loop vectorize(disable)")
#define DACTYL_NO_TREE_VECTORIZE
#else
#define DACTYL_SCALAR_LOOP
#define DACTYL_NO_TREE_VECTORIZE __attribute__((optimize("no-tree-vectorize")))
#endif
DACTYL_NO_TREE_VECTORIZE void ChannelValues(const ChannelFactor* factors, int count,
                                            const Phase& phase, float* value) {
  DACTYL_SCALAR_LOOP
  for (int k = 0; k < count; ++k) {
    value[k] = phase.values[factors[k].dof] * factors[k].factor;
  }
  for (int k = count; k % 4 != 0; ++k) value[k] = 0;
}
#undef DACTYL_SCALAR_LOOP
#undef DACTYL_NO_TREE_VECTORIZE

}  // namespace

namespace {

// The FK body, inlined into one kernel per instruction set.
__attribute__((always_inline)) inline void Kernel(const HandModel* model, const Phase* phase,
                                                  Transform* output) {
  const Channel* channels = model->channels().data();
  const ChannelFactor* factors = model->channel_factors().data();
  const int channel_count = model->channel_count();

  // All channel values first, then every sine and cosine in one pass.
  float value[kMaxChannels];
  float sin_v[kMaxChannels];
  float cos_v[kMaxChannels];
  ChannelValues(factors, channel_count, *phase, value);
  internal::SinCos(value, sin_v, cos_v, channel_count);

  const std::vector<HandNode>& nodes = model->nodes();
  const int node_count = model->node_count();
  Columns work[kMaxNodes];
  for (int i = 0; i < node_count; ++i) {
    const HandNode& node = nodes[i];
    const int begin = model->channel_begin(i);
    // The columns live in registers until the node is done: a column chosen
    // by index would go through memory.
    Columns m;
    const HandModel::JointShape shape = model->joint_shape(i);
    if (shape == HandModel::JointShape::kHinge) {
      m = work[node.parent];
      m.t += m.y * Splat(node.offset.y);
      Turn(m.y, m.z, sin_v[begin], cos_v[begin]);
    } else if (shape == HandModel::JointShape::kKnuckle) {
      m = work[node.parent];
      m.t += RotateBy(m, node.offset);
      Turn(m.x, m.y, sin_v[begin], cos_v[begin]);
      Turn(m.y, m.z, sin_v[begin + 1], cos_v[begin + 1]);
    } else {
      if (node.parent < 0) {
        m.x = V4{1, 0, 0, 0};
        m.y = V4{0, 1, 0, 0};
        m.z = V4{0, 0, 1, 0};
        m.t = Load(node.offset);
      } else {
        m = work[node.parent];
        m.t += RotateBy(m, node.offset);
      }
      if (node.has_rest) {
        const V4 x = RotateBy(m, node.rest.x);
        const V4 y = RotateBy(m, node.rest.y);
        m.z = RotateBy(m, node.rest.z);
        m.x = x;
        m.y = y;
      }
      const int end = model->channel_begin(i + 1);
      for (int k = begin; k < end; ++k) {
        const Channel& ch = channels[k];
        if (ch.kind == Channel::Kind::kRotate) {
          switch (ch.axis) {
            case 0:
              Turn(m.y, m.z, sin_v[k], cos_v[k]);
              break;
            case 1:
              Turn(m.z, m.x, sin_v[k], cos_v[k]);
              break;
            default:
              Turn(m.x, m.y, sin_v[k], cos_v[k]);
              break;
          }
        } else {
          const V4 axis = ch.axis == 0 ? m.x : ch.axis == 1 ? m.y : m.z;
          m.t += axis * Splat(value[k]);
        }
      }
    }
    work[i] = m;
    if (i + 1 < node_count) {
      // Four overlapping 16-byte stores, in address order: each one's
      // unused lane lands where the next store writes (the last one's in
      // output[i + 1], written next).
      char* out = reinterpret_cast<char*>(&output[i]);
      __builtin_memcpy(out, &m.x, 16);
      __builtin_memcpy(out + 12, &m.y, 16);
      __builtin_memcpy(out + 24, &m.z, 16);
      __builtin_memcpy(out + 36, &m.t, 16);
    } else {
      output[i] = {Store(m.x), Store(m.y), Store(m.z), Store(m.t)};
    }
  }
}

void PortableKernel(const HandModel* model, const Phase* phase, Transform* output) {
  Kernel(model, phase, output);
}

// AVX2 and FMA (x86-64-v3): the same code, fused multiply-adds and
// three-operand instructions.
DACTYL_AVX2_TARGET void Avx2Kernel(const HandModel* model, const Phase* phase, Transform* output) {
  Kernel(model, phase, output);
}

}  // namespace

bool ForwardKinematicsUsesAvx2() { return internal::CpuHasAvx2(); }

bool ForwardKinematicsJob::Validate() const {
  return model != nullptr && phase != nullptr && output != nullptr && model->node_count() > 0 &&
         model->node_count() <= kMaxNodes && output_size >= model->node_count() &&
         model->channel_count() <= kMaxChannels;
}

bool ForwardKinematicsJob::Run() const {
  if (!Validate()) return false;
  if (!portable && internal::CpuHasAvx2()) {
    Avx2Kernel(model, phase, output);
  } else {
    PortableKernel(model, phase, output);
  }
  return true;
}

bool ComputeForwardKinematics(const HandModel& model, const Phase& phase, Transform* output,
                              int output_size) {
  ForwardKinematicsJob job;
  job.model = &model;
  job.phase = &phase;
  job.output = output;
  job.output_size = output_size;
  return job.Run();
}

}  // namespace dactyl
