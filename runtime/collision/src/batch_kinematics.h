// SPDX-License-Identifier: MIT
// Forward kinematics of many poses at once: eight poses side by side in the
// lanes of one vector register (SIMD across poses), so every multiply of
// the FK serves eight poses. The collision sweeps need hundreds of poses a
// transition; this is their engine.
//
// Poses, transforms and capsule ends are stored in blocks of kBatchLanes
// poses, component by component (structure of arrays); the accessors hide
// the layout. Lanes past size() in the last block are padding: their poses
// are the rest pose and their results are not to be read (a block test's
// least lane includes them).
#ifndef DACTYL_COLLISION_SRC_BATCH_KINEMATICS_H_
#define DACTYL_COLLISION_SRC_BATCH_KINEMATICS_H_

#include <limits>
#include <utility>
#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/model/transform.h"

namespace dactyl {

inline constexpr int kBatchLanes = 8;

// Many phases: DOF d of pose i at dof(i / kBatchLanes, d)[i % kBatchLanes].
class PoseBatch {
 public:
  // Room for `count` poses; those not set later are to be taken as
  // unspecified (the padding lanes after them are rest poses).
  void Resize(int count);
  int size() const { return count_; }
  int blocks() const { return (count_ + kBatchLanes - 1) / kBatchLanes; }

  // Set, SetLerp and Get: 0 <= i < size(); SetLerpBlock: 0 <= block < blocks().
  void Set(int i, const Phase& phase);
  // pose i = a + (b - a) * s, the runtime's interpolation between two keys.
  void SetLerp(int i, const Phase& a, const Phase& b, float s);
  // SetLerp of the eight poses of a block at once, lane k at s[k].
  void SetLerpBlock(int block, const Phase& a, const Phase& b, const float* s);
  Phase Get(int i) const;
  const float* dof(int block, int d) const {
    return &values_[(static_cast<size_t>(block) * kDofCount + d) * kBatchLanes];
  }

 private:
  int count_ = 0;
  std::vector<float> values_;
};

// The model-space transform of every node of every pose of a batch.
class TransformBatch {
 public:
  int size() const { return count_; }
  Transform Get(int pose, int node) const;

 private:
  friend bool ComputeForwardKinematicsBatch(const HandModel&, const PoseBatch&, TransformBatch*,
                                            bool);
  int count_ = 0;
  int nodes_ = 0;
  std::vector<float> values_;  // [block][node][12 components][lane].
};

// FK of every pose of `poses` into `out` (resized). False, writing nothing,
// when the model is too large for the FK (kMaxNodes, kMaxChannels).
// `portable` picks the baseline x86-64 kernel even on AVX2 machines.
bool ComputeForwardKinematicsBatch(const HandModel& model, const PoseBatch& poses,
                                   TransformBatch* out, bool portable = false);

// The model-space ends of every collision capsule of every pose, and the
// separation of capsule pairs: the distance between their axes minus both
// radii (negative when they overlap).
class CapsuleBatch {
 public:
  explicit CapsuleBatch(const CollisionModel& collisions);

  int size() const { return count_; }
  // Capsules of every pose of `poses`, FK included, in one pass per block
  // (the node transforms are not kept: they stay in registers, and only
  // those a later node starts from go through a local buffer).
  bool Compute(const HandModel& model, const PoseBatch& poses, bool portable = false);
  // Capsules from transforms computed before.
  void Compute(const TransformBatch& transforms);

  Vec3 End(int pose, int capsule, int end) const;
  // Separations of every pair of CollisionModel::pairs() at every pose:
  // pair p's at separation[p * stride() + i].
  void PairSeparations(float* separation) const;
  int stride() const { return (count_ + kBatchLanes - 1) / kBatchLanes * kBatchLanes; }
  // One pair at one pose (scalar).
  float Separation(int pose, int a, int b) const;
  // Separations of many (pose, capsule a, capsule b) tests, eight tests a
  // vector: out[i] for tests[i].
  struct Test {
    int pose, a, b;
  };
  void Separations(const Test* tests, int count, float* out) const;
  // One pair at all eight poses of a block (poses 8 * block ... + 7), no
  // gathering: out[i * 8 + lane] for tests[i], and (unless null) least[i]
  // the least of them, in order, stopping after the first test with a
  // separation below `stop_below`. Returns how many tests were made.
  struct BlockTest {
    int block, a, b;
  };
  int BlockSeparations(const BlockTest* tests, int count, float* out, float* least = nullptr,
                       float stop_below = -std::numeric_limits<float>::infinity()) const;

  // Every method above with the baseline x86-64 kernels even on AVX2
  // machines (tests of those kernels).
  void set_portable(bool portable) { portable_ = portable; }

 private:
  const float* Block(int block, int capsule) const {
    return &ends_[(static_cast<size_t>(block) * capsule_count() + capsule) * 6 * kBatchLanes];
  }
  int capsule_count() const { return static_cast<int>(collisions_->capsules().size()); }
  void Resize(int count);

  const CollisionModel* collisions_;
  int count_ = 0;
  bool portable_ = false;
  std::vector<float> ends_;  // [block][capsule][ax ay az bx by bz][lane].
  // Per capsule: its squared length (a rigid capsule keeps it) and the
  // reciprocal.
  std::vector<float> length2_, inv_length2_;
};

// out[i] = the distance between segments p1[i]-q1[i] and p2[i]-q2[i], eight
// at a time (the kernel of CapsuleBatch's separations).
void SegmentDistances(const Vec3* p1, const Vec3* q1, const Vec3* p2, const Vec3* q2, int count,
                      float* out);

}  // namespace dactyl

#endif  // DACTYL_COLLISION_SRC_BATCH_KINEMATICS_H_
