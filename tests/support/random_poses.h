// SPDX-License-Identifier: MIT
// Random phases with every DOF inside its documented limits, for the FK
// tests and benchmarks; and a batch holding given phases.
#ifndef DACTYL_TESTS_SUPPORT_RANDOM_POSES_H_
#define DACTYL_TESTS_SUPPORT_RANDOM_POSES_H_

#include <vector>

#include "batch_kinematics.h"
#include "dactyl/model/phase.h"

namespace dactyl::testing {

std::vector<Phase> RandomPoses(int count, unsigned seed);

PoseBatch BatchOf(const std::vector<Phase>& poses);

// `count` poses evenly along the straight path from `a` to `b`, ends included.
PoseBatch BatchAlong(const Phase& a, const Phase& b, int count);

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_SUPPORT_RANDOM_POSES_H_
