// SPDX-License-Identifier: MIT
// Timing settings of an alphabet and the paper's transition rule.
//
// The time between two phases comes from the biggest single-DOF difference:
// max over DOFs of |delta| / speed(DOF), never less than a floor. All times
// are in seconds and are divided by the global speed factor when spelled.
#ifndef DACTYL_MOTION_TIMING_H_
#define DACTYL_MOTION_TIMING_H_

#include <array>

#include "dactyl/model/dof.h"
#include "dactyl/model/phase.h"

namespace dactyl {

struct TimingSettings {
  float rotation_speed = 400;    // Default speed of rotations, deg/s (> 0).
  float translation_speed = 30;  // Default speed of translations, cm/s (> 0).
  // Per-DOF overrides of the defaults above; 0 means "use the default".
  std::array<float, kDofCount> dof_speeds{};
  float min_transition = 0.08f;        // Floor of a transition, s (>= 0).
  float hold = 0.14f;                  // Pause at a letter's hold phase, s.
  float word_end_hold_factor = 1.75f;  // Hold multiplier for a word's last letter.
  float word_pause = 0.25f;            // Extra pause between words, s.
  float clause_pause = 0.3f;           // Pause for , ; : and other punctuation, s.
  float sentence_pause = 0.5f;         // Pause for . ! ?, s.
  float double_letter_slide = 3;       // Sideways slide of a doubled letter, cm.

  // The speed of DOF `dof`, in its unit per second.
  float SpeedOf(int dof) const;

  bool operator==(const TimingSettings& o) const;
  bool operator!=(const TimingSettings& o) const { return !(*this == o); }
};

// Time to move from `a` to `b` at speed factor 1, in seconds. When
// `limiting_dof` is not null it receives the DOF that set the time (-1 when
// the floor did).
float TransitionDuration(const Phase& a, const Phase& b, const TimingSettings& timing,
                         int* limiting_dof = nullptr);

// 1 / SpeedOf(dof) for every DOF, for code that times many transitions.
using DofPace = std::array<float, kDofCount>;
DofPace SecondsPerUnit(const TimingSettings& timing);

// The same rule with the pace computed once.
float TransitionDuration(const Phase& a, const Phase& b, const DofPace& pace, float min_transition,
                         int* limiting_dof = nullptr);

}  // namespace dactyl

#endif  // DACTYL_MOTION_TIMING_H_
