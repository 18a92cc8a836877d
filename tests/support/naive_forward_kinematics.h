// SPDX-License-Identifier: MIT
// The obvious forward kinematics: glm::translate and glm::rotate for every
// offset and axis, full 4x4 products. Slow on purpose; the tests and the
// benchmark measure dactyl's FK against it.
#ifndef DACTYL_TESTS_SUPPORT_NAIVE_FORWARD_KINEMATICS_H_
#define DACTYL_TESTS_SUPPORT_NAIVE_FORWARD_KINEMATICS_H_

#include <glm/mat4x4.hpp>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/transform.h"

namespace dactyl::testing {

// Model-space matrices of every node of `model` posed by `phase`, written
// into `out` (resized to the node count).
void NaiveForwardKinematics(const HandModel& model, const Phase& phase,
                            std::vector<glm::mat4>* out);

// The largest absolute difference between the entries of `a` (rotation and
// translation) and `b`.
float MaxDifference(const Transform& a, const glm::mat4& b);

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_SUPPORT_NAIVE_FORWARD_KINEMATICS_H_
