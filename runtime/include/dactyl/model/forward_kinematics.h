// SPDX-License-Identifier: MIT
// Forward kinematics: from one phase to the model-space transform of every
// node, as in the paper: M_id = M_h * R_w * T_ip * R_ip * T_im * R_im * ...
//
// For each node, local = T(offset) * rest * channel_1 * channel_2 * ..., and
// model[i] = model[parent[i]] * local. The job is a plain value: inputs and a
// caller-owned output buffer, no allocation, usable from any thread.
#ifndef DACTYL_MODEL_FORWARD_KINEMATICS_H_
#define DACTYL_MODEL_FORWARD_KINEMATICS_H_

#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/transform.h"

namespace dactyl {

// The largest number of nodes and of channels a model may have for
// ForwardKinematicsJob.
inline constexpr int kMaxNodes = 64;
inline constexpr int kMaxChannels = 128;

struct ForwardKinematicsJob {
  const HandModel* model = nullptr;
  const Phase* phase = nullptr;
  Transform* output = nullptr;  // model->node_count() transforms.
  int output_size = 0;
  // Use the baseline x86-64 kernel even where AVX2 and FMA are available
  // (the tests compare both kernels; results agree to float rounding).
  bool portable = false;

  // True when every input is set and the output is large enough.
  bool Validate() const;
  // Computes the transforms; returns false (writing nothing) when invalid.
  bool Run() const;
};

// True when this CPU runs the AVX2/FMA kernel (x86-64-v3).
bool ForwardKinematicsUsesAvx2();

// Convenience: FK of `phase` into `output`, sized to the model.
bool ComputeForwardKinematics(const HandModel& model, const Phase& phase, Transform* output,
                              int output_size);

}  // namespace dactyl

#endif  // DACTYL_MODEL_FORWARD_KINEMATICS_H_
