// SPDX-License-Identifier: MIT
#include "dactyl/motion/timing.h"

#include <cmath>

namespace dactyl {

float TimingSettings::SpeedOf(int dof) const {
  if (dof_speeds[dof] > 0) return dof_speeds[dof];
  return GetDofInfo(dof).unit == DofUnit::kDegrees ? rotation_speed : translation_speed;
}

bool TimingSettings::operator==(const TimingSettings& o) const {
  return rotation_speed == o.rotation_speed && translation_speed == o.translation_speed &&
         dof_speeds == o.dof_speeds && min_transition == o.min_transition && hold == o.hold &&
         word_end_hold_factor == o.word_end_hold_factor && word_pause == o.word_pause &&
         clause_pause == o.clause_pause && sentence_pause == o.sentence_pause &&
         double_letter_slide == o.double_letter_slide;
}

DofPace SecondsPerUnit(const TimingSettings& timing) {
  DofPace pace;
  for (int i = 0; i < kDofCount; ++i) pace[i] = 1.f / timing.SpeedOf(i);
  return pace;
}

float TransitionDuration(const Phase& a, const Phase& b, const DofPace& pace, float min_transition,
                         int* limiting_dof) {
  float longest = min_transition;
  int limit = -1;
  for (int i = 0; i < kDofCount; ++i) {
    const float t = std::fabs(b[i] - a[i]) * pace[i];
    if (t > longest) {
      longest = t;
      limit = i;
    }
  }
  if (limiting_dof != nullptr) *limiting_dof = limit;
  return longest;
}

float TransitionDuration(const Phase& a, const Phase& b, const TimingSettings& timing,
                         int* limiting_dof) {
  return TransitionDuration(a, b, SecondsPerUnit(timing), timing.min_transition, limiting_dof);
}

}  // namespace dactyl
