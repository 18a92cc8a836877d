// SPDX-License-Identifier: MIT
#include "dactyl/motion/sample.h"

#include <algorithm>

namespace dactyl {
namespace {

// Easing of one segment: starts and ends with zero speed at stop keys and
// keeps a steady speed through the others. Maps [0, 1] onto [0, 1].
inline float Ease(float s, bool from_stop, bool to_stop) {
  if (from_stop && to_stop) return s * s * (3 - 2 * s);
  if (from_stop) return s * s * (2 - s);
  if (to_stop) {
    const float r = 1 - s;
    return 1 - r * r * (2 - r);
  }
  return s;
}

// Samples segment [keys[k], keys[k + 1]] at `time`.
TimelineSample SampleSegment(const Timeline& timeline, int k, float time, Phase* pose) {
  const std::vector<TimelineKey>& keys = timeline.keys;
  if (keys.size() == 1) {
    *pose = keys[0].pose;
    return {keys[0].letter, keys[0].phase};
  }
  const TimelineKey& a = keys[k];
  const TimelineKey& b = keys[k + 1];
  const float span = b.time - a.time;
  float s = span > 0 ? (time - a.time) / span : 1.f;
  s = std::clamp(s, 0.f, 1.f);
  const float f = Ease(s, a.stop, b.stop);
  for (int i = 0; i < kDofCount; ++i) {
    (*pose)[i] = a.pose[i] + (b.pose[i] - a.pose[i]) * f;
  }
  if (s <= 0 && k == 0) return {a.letter, a.phase};
  return {b.letter, b.phase};
}

// The segment [keys[k], keys[k + 1]] holding `time`, by binary search.
int FindSegment(const std::vector<TimelineKey>& keys, float time) {
  const auto after = std::upper_bound(keys.begin(), keys.end(), time,
                                      [](float t, const TimelineKey& key) { return t < key.time; });
  const int k = static_cast<int>(after - keys.begin()) - 1;
  return std::clamp(k, 0, std::max(0, static_cast<int>(keys.size()) - 2));
}

}  // namespace

TimelineSample SampleTimeline(const Timeline& timeline, float time, Phase* pose) {
  if (timeline.keys.empty()) {
    *pose = Phase{};
    return {};
  }
  return SampleSegment(timeline, FindSegment(timeline.keys, time), time, pose);
}

TimelineSample TimelineSampler::Sample(float time, Phase* pose) {
  const std::vector<TimelineKey>& keys = timeline_->keys;
  const int last_segment = static_cast<int>(keys.size()) - 2;
  if (last_segment < 0) return SampleTimeline(*timeline_, time, pose);
  if (segment_ > last_segment || time < keys[segment_].time) {
    segment_ = FindSegment(keys, time);  // Jumped back: search again.
  }
  while (segment_ < last_segment && keys[segment_ + 1].time <= time) {
    ++segment_;
  }
  return SampleSegment(*timeline_, segment_, time, pose);
}

}  // namespace dactyl
