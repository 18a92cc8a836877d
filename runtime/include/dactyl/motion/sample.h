// SPDX-License-Identifier: MIT
// Sampling a timeline at a time: the pose, the current letter and phase.
#ifndef DACTYL_MOTION_SAMPLE_H_
#define DACTYL_MOTION_SAMPLE_H_

#include "dactyl/model/phase.h"
#include "dactyl/motion/timeline.h"

namespace dactyl {

// What the hand is doing at a time.
struct TimelineSample {
  int letter = -1;  // Index into Timeline::letters of the letter the hand is
                    // at or moving toward; -1 for an empty timeline.
  int phase = -1;   // Phase of that letter's gesture.
};

// Samples `timeline` at `time` (clamped to [0, Duration()]) into `pose`.
// An empty timeline gives the rest pose. Binary search: O(log keys).
TimelineSample SampleTimeline(const Timeline& timeline, float time, Phase* pose);

// Samples one timeline at times that mostly increase (playback): remembers
// where it was, so each sample is O(1) on average. Allocation-free.
class TimelineSampler {
 public:
  explicit TimelineSampler(const Timeline& timeline) : timeline_(&timeline) {}
  TimelineSample Sample(float time, Phase* pose);

 private:
  const Timeline* timeline_;
  int segment_ = 0;
};

}  // namespace dactyl

#endif  // DACTYL_MOTION_SAMPLE_H_
