// SPDX-License-Identifier: MIT
// Inverse kinematics for posing by hand: moves one chain's DOFs, inside
// their limits, so that a point of a node follows a target (the editor's
// viewport drag). Damped least squares on a numeric Jacobian; every other
// DOF stays.
#ifndef DACTYL_MODEL_INVERSE_KINEMATICS_H_
#define DACTYL_MODEL_INVERSE_KINEMATICS_H_

#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/transform.h"

namespace dactyl {

// The DOFs that move `node` relative to the palm: its own and its
// ancestors' channels below the palm (a finger's or the thumb's), or, for
// the palm itself or with `with_wrist`, the wrist's too (wrist_x, wrist_z;
// never the hand's place or the forearm's turn). In DOF order; none for
// the forearm.
std::vector<int> IkDofs(const HandModel& model, int node, bool with_wrist);

struct IkGoal {
  int node = 0;
  Vec3 local;   // The point, in the node's frame (metres).
  Vec3 target;  // Where it should be, in model space (metres).
};

// Moves `dofs` of `pose` so that the goal's point comes nearest the
// target: at most `iterations` damped steps, each clamped to the limits.
// Returns the distance left, metres. A target out of reach leaves the
// chain at the pose nearest it (at a limit or stretched out), the same
// pose however often it is asked again.
float SolveIk(const HandModel& model, const IkGoal& goal, const std::vector<int>& dofs, Phase* pose,
              int iterations = 8);

}  // namespace dactyl

#endif  // DACTYL_MODEL_INVERSE_KINEMATICS_H_
