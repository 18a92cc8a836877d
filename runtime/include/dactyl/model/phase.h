// SPDX-License-Identifier: MIT
// A phase: the 21 DOF values of one hand pose.
#ifndef DACTYL_MODEL_PHASE_H_
#define DACTYL_MODEL_PHASE_H_

#include <array>
#include <cassert>

#include "dactyl/model/dof.h"

namespace dactyl {

// One pose of the hand: a value for every DOF, in the DOF's unit (degrees or
// centimetres). A value-initialized Phase is the rest pose.
struct Phase {
  std::array<float, kDofCount> values{};

  // 0 <= i < kDofCount.
  float& operator[](int i) {
    assert(i >= 0 && i < kDofCount);
    return values[i];
  }
  float operator[](int i) const {
    assert(i >= 0 && i < kDofCount);
    return values[i];
  }
  float& operator[](Dof d) { return values[static_cast<int>(d)]; }
  float operator[](Dof d) const { return values[static_cast<int>(d)]; }

  bool operator==(const Phase& other) const { return values == other.values; }
  bool operator!=(const Phase& other) const { return values != other.values; }
};

// True when every value lies within its DOF's anatomical limits.
bool IsWithinLimits(const Phase& phase);

}  // namespace dactyl

#endif  // DACTYL_MODEL_PHASE_H_
