// SPDX-License-Identifier: MIT
#include "dactyl/forward_kinematics.h"

#include "fast_trig.h"

namespace dactyl {
namespace {

constexpr float kDegToRad = 0.0174532925199432958f;

// m = m * rotation of `angle` about m's own axis `axis`, given its sine and
// cosine: only the two other columns change.
inline void RotateColumns(Transform& m, int axis, float s, float c) {
  Vec3* cols[3] = {&m.x, &m.y, &m.z};
  Vec3& u = *cols[(axis + 1) % 3];
  Vec3& v = *cols[(axis + 2) % 3];
  const Vec3 nu = u * c + v * s;
  const Vec3 nv = v * c - u * s;
  u = nu;
  v = nv;
}

}  // namespace

bool ForwardKinematicsJob::Validate() const {
  return model != nullptr && phase != nullptr && output != nullptr &&
         model->node_count() > 0 && output_size >= model->node_count() &&
         model->channel_count() <= kMaxChannels;
}

bool ForwardKinematicsJob::Run() const {
  if (!Validate()) return false;
  const Channel* channels = model->channels().data();
  const int channel_count = model->channel_count();

  // All channel values first, then every sine and cosine in one pass.
  float value[kMaxChannels];
  float sin_v[kMaxChannels];
  float cos_v[kMaxChannels];
  for (int k = 0; k < channel_count; ++k) {
    const Channel& ch = channels[k];
    const float unit = ch.kind == Channel::Kind::kRotate ? kDegToRad : 1.f;
    value[k] = (*phase)[ch.dof] * ch.scale * unit;
  }
  internal::SinCos(value, sin_v, cos_v, channel_count);

  const std::vector<HandNode>& nodes = model->nodes();
  const int node_count = model->node_count();
  for (int i = 0; i < node_count; ++i) {
    const HandNode& node = nodes[i];
    Transform m;
    if (node.parent < 0) {
      m.t = node.offset;
    } else {
      const Transform& p = output[node.parent];
      m.x = p.x;
      m.y = p.y;
      m.z = p.z;
      m.t = p.Apply(node.offset);
    }
    if (node.has_rest) {
      const Vec3 x = m.Rotate(node.rest.x);
      const Vec3 y = m.Rotate(node.rest.y);
      const Vec3 z = m.Rotate(node.rest.z);
      m.x = x;
      m.y = y;
      m.z = z;
    }
    const int end = model->channel_begin(i + 1);
    for (int k = model->channel_begin(i); k < end; ++k) {
      const Channel& ch = channels[k];
      if (ch.kind == Channel::Kind::kRotate) {
        RotateColumns(m, ch.axis, sin_v[k], cos_v[k]);
      } else {
        const Vec3& axis = ch.axis == 0 ? m.x : ch.axis == 1 ? m.y : m.z;
        m.t = m.t + axis * value[k];
      }
    }
    output[i] = m;
  }
  return true;
}

bool ComputeForwardKinematics(const HandModel& model, const Phase& phase,
                              Transform* output, int output_size) {
  ForwardKinematicsJob job;
  job.model = &model;
  job.phase = &phase;
  job.output = output;
  job.output_size = output_size;
  return job.Run();
}

}  // namespace dactyl
