// SPDX-License-Identifier: MIT
// A gesture: the phases that form one letter.
//
// A gesture has at least two phases. The last is the release phase, which
// frees the fingers before the next letter; the penultimate is the letter's
// hold phase, where the hand pauses. Phases before the hold lead into it: the
// hand moves through them without stopping (J and Z trace their path so).
#ifndef DACTYL_MOTION_GESTURE_H_
#define DACTYL_MOTION_GESTURE_H_

#include <cassert>
#include <cstddef>
#include <vector>

#include "dactyl/model/phase.h"

namespace dactyl {

inline constexpr int kMinPhasesPerGesture = 2;
// The most phases a gesture file may hold (a letter has a handful; J and Z
// a dozen): more is refused, so a hostile file cannot take unbounded time
// in timing, sweeps and rendering.
inline constexpr int kMaxPhasesPerGesture = 1000;
// The largest gesture file read: 1,000 phases take about 470 KB.
inline constexpr size_t kMaxGestureFileBytes = 4u << 20;

struct Gesture {
  std::vector<Phase> phases;

  // True when the gesture has at least kMinPhasesPerGesture phases.
  bool IsValid() const { return static_cast<int>(phases.size()) >= kMinPhasesPerGesture; }
  // Index of the hold phase (penultimate) and of the release phase (last);
  // negative for a gesture of fewer phases (an author's letter being made:
  // no phase is the hold then).
  int HoldIndex() const { return static_cast<int>(phases.size()) - 2; }
  int ReleaseIndex() const { return static_cast<int>(phases.size()) - 1; }
  // The hold and release phases. Require IsValid().
  const Phase& Hold() const {
    assert(IsValid());
    return phases[HoldIndex()];
  }
  const Phase& Release() const {
    assert(IsValid());
    return phases[ReleaseIndex()];
  }

  bool operator==(const Gesture& other) const { return phases == other.phases; }
  bool operator!=(const Gesture& other) const { return !(*this == other); }
};

}  // namespace dactyl

#endif  // DACTYL_MOTION_GESTURE_H_
