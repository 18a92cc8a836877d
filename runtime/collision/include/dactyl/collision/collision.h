// SPDX-License-Identifier: MIT
// Collisions between the hand's parts: a capsule per finger and thumb
// segment and for the forearm (from the hand-model file's lengths and
// radii), and four capsules spanning the palm. A check reports every pair of
// non-adjacent parts (not a segment and its own parent) that penetrate each
// other by more than a tolerance; contact is allowed.
// The swept check of transitions is in transition_sweep.h.
#ifndef DACTYL_COLLISION_COLLISION_H_
#define DACTYL_COLLISION_COLLISION_H_

#include <string>
#include <utility>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/transform.h"

namespace dactyl {

inline constexpr float kDefaultCollisionTolerance = 0.001f;  // 1 mm

// A capsule in its node's frame: the segment from a to b, swept by radius.
struct CollisionCapsule {
  int node = 0;
  std::string name;  // "index_3", "palm (middle)".
  Vec3 a, b;         // Metres, node frame.
  float radius = 0;  // Metres.
};

// One penetration at one pose.
struct Contact {
  int capsule_a = 0;  // Indices into CollisionModel::capsules().
  int capsule_b = 0;
  float depth = 0;  // How far they overlap, metres (> tolerance).
};

class CollisionModel {
 public:
  // Capsules for every node of `model` with a length and a radius (the palm
  // gets four, over the finger metacarpals), and the pairs to check.
  explicit CollisionModel(const HandModel& model);

  const std::vector<CollisionCapsule>& capsules() const { return capsules_; }
  int pair_count() const { return static_cast<int>(pairs_.size()); }
  // The pairs of capsule indices that are checked (a < b).
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }

  // The contacts deeper than `tolerance` at the pose given by FK `nodes`,
  // deepest first, appended to `out` (cleared first).
  void Check(const Transform* nodes, float tolerance, std::vector<Contact>* out) const;

 private:
  std::vector<CollisionCapsule> capsules_;
  std::vector<std::pair<int, int>> pairs_;
};

// The deepest contact of one pair met along a motion.
struct SweptContact {
  Contact contact;
  float time = 0;  // When (or where along the path) it was deepest.
};

// Squared distance between segments p1-q1 and p2-q2.
float SegmentDistanceSquared(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2);

}  // namespace dactyl

#endif  // DACTYL_COLLISION_COLLISION_H_
