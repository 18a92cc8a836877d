// SPDX-License-Identifier: MIT
// The swept collision check of one transition, by conservative bounds: the
// separation of every capsule pair along the straight path between two keys
// is bounded from the model's lengths (its speed, its curvature, and a
// plane bound for fingers that only flex), and intervals are halved only
// where the bound could hide a contact deeper than tolerance +
// kMaxHiddenPenetration. The derivation, its constants and the tests that
// keep it: docs/collisions.md, "The sweep". Private to dactyl_collision.
#ifndef DACTYL_COLLISION_SRC_TRANSITION_SWEEP_H_
#define DACTYL_COLLISION_SRC_TRANSITION_SWEEP_H_

#include <limits>
#include <utility>
#include <vector>

#include "batch_kinematics.h"
#include "dactyl/collision/collision.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/motion/timeline.h"
#include "dactyl/progress.h"

namespace dactyl {

inline constexpr float kMaxHiddenPenetration = 0.001f;  // 1 mm

// One end of a path: its pose and every pair's separation there.
struct SweepEnd {
  Phase pose;
  std::vector<float> separations;  // By CollisionModel::pairs() index.
  // The least of the separations (Prepare sets it; a SweepEnd made
  // otherwise has every pair checked for contact at the end).
  float least = -std::numeric_limits<float>::infinity();
};

class TransitionSweeper {
 public:
  // Both must outlive the sweeper.
  TransitionSweeper(const HandModel& model, const CollisionModel& collisions);

  SweepEnd Prepare(const Phase& pose);
  // Many ends at once (eight poses a vector): (*result)[i] for poses[i].
  std::vector<SweepEnd> Prepare(const std::vector<Phase>& poses);

  // The deepest sampled contact of each capsule pair that penetrates by
  // more than `tolerance` on the path from `a` to `b`, deepest first, into
  // `out` (cleared first); SweptContact::time is the path fraction f.
  void Sweep(const SweepEnd& a, const SweepEnd& b, float tolerance, std::vector<SweptContact>* out);
  void Sweep(const Phase& a, const Phase& b, float tolerance, std::vector<SweptContact>* out) {
    Sweep(Prepare(a), Prepare(b), tolerance, out);
  }

  // Many paths at once, their midpoints computed together (fuller
  // batches, one pass a level): (*out)[i] is what Sweep would give for
  // paths[i]. The ends must outlive the call. `progress` hears of the
  // paths swept (once before the first and then after every 16);
  // false when it stopped the sweep, which leaves `out` incomplete.
  struct Path {
    const SweepEnd* from;
    const SweepEnd* to;
  };
  bool SweepMany(const std::vector<Path>& paths, float tolerance,
                 std::vector<std::vector<SweptContact>>* out, const ProgressHook& progress = {});

  // With `first_only`, a sweep stops at the first contact it finds and
  // reports it: enough to know that a path collides, and by what, without
  // the deepest of every pair. (Pairs in contact at an end are all
  // reported; the eighths test a path's pairs one by one, the likeliest to
  // collide first, and stop at the first that does; a deeper level reports
  // the contacts of all its midpoints.)
  void set_first_contact_only(bool first_only) { first_only_ = first_only; }
  // The baseline x86-64 kernels even on AVX2 machines (tests of those
  // kernels).
  void set_portable(bool portable) {
    portable_ = portable;
    capsules_.set_portable(portable);
  }

  // Distinct poses whose capsules were computed, over all sweeps (for
  // benchmarks and tests of the refinement; the eighths' spare lane, a
  // repeat of a path's midpoint, is not counted).
  long long poses_evaluated() const { return poses_evaluated_; }
  // The least separation (axis distance minus radii, metres) that the
  // planes of two fingers, or a finger's plane and a palm capsule, allow
  // capsule pair `pair` anywhere on the path a -> b (see the top of the
  // file); -infinity unless the pair's capsules lie on two different planar
  // fingers, or one in the palm and one on a planar finger.
  float PlaneBound(int pair, const Phase& a, const Phase& b);
  // The bounds on the motion of capsule pair `pair`'s points relative to
  // each other on the path a -> b (see the top of the file), per unit of
  // the path fraction f: speed V_a + V_b (metres) and acceleration
  // W_a (2 Vw_a + V_a) + W_b (2 Vw_b + V_b) (metres).
  struct PairMotion {
    float speed, accel;
  };
  PairMotion Motion(int pair, const Phase& a, const Phase& b);
  // When set, every pair test of later sweeps between their ends is
  // appended to `trace` (the benchmark repeats exactly these tests through
  // another library; the ends' tests are Prepare's). SweepMany appends
  // all its paths' tests, level by level, interleaved.
  struct PairTest {
    float s;   // Path fraction.
    int pair;  // Index into CollisionModel::pairs().
  };
  void set_trace(std::vector<PairTest>* trace) { trace_ = trace; }
  // When set, the ends of every path later sweeps take are appended to
  // `paths` (a benchmark checks the same paths another way).
  void set_path_trace(std::vector<std::pair<Phase, Phase>>* paths) { path_trace_ = paths; }

  // One channel's bounds for a capsule's points: metres and radians they
  // can move and turn per unit of the DOF.
  struct Reach {
    int dof;
    float speed, turn;
    float whole;  // As speed, by the points' whole distance from the joint.
  };

 private:
  // A pair still to be proven free on one interval of one path.
  struct Item {
    int interval;  // Index into the level's intervals.
    int pair;      // Index into CollisionModel::pairs().
    float g0, g1;  // Its separation at both ends.
    float speed;   // V_a + V_b on its path.
    float accel;   // The bound on its points' relative acceleration.
  };
  struct Interval {
    int path;
    float s0, s1;
  };
  static void SetItem(Item* item, int interval, int pair, float g0, float g1, float speed,
                      float accel);
  // Hands an item of `pair` on to the next level as next_items_[(*next)++],
  // in the interval *child, which is first made from `span` when it is -1
  // (the eighths and the deeper levels alike).
  void HandOn(int* child, const Interval& span, const Item& item, float g0, float g1, size_t* next);
  // The paths' first level: every pair's ends, speed bound and plane bound.
  void StartPaths(const Path* paths, size_t n, float tolerance);
  // The first three levels of halving at once: each path's seven points
  // k/8 computed together, each pair's separations there one vector (no
  // gathering), then the halving's decisions made from them; leaves the
  // eighths that still need refinement as the next level's items.
  void SweepEighths(const Path* paths, float tolerance);
  // SweepMany of up to a few dozen paths; out[i] for paths[i].
  void SweepChunk(const Path* paths, size_t n, float tolerance, std::vector<SweptContact>* out);
  void Record(int path, int pair, float separation, float s, float tolerance);
  void SetSpreads(const Phase& a, const Phase& b);
  // reach_speed_ and reach_accel_ for the path a -> b.
  void SetReach(const Phase& a, const Phase& b);

  // A finger that stays in one plane: its knuckle's spread channel (DOF,
  // radians per unit) and the knuckle's place in the palm.
  struct PlanarFinger {
    int dof;
    float factor;
    float x, y;
  };
  std::vector<PlanarFinger> fingers_;
  std::vector<int> capsule_finger_;  // Index into fingers_, or -1.
  std::vector<float> capsule_span_;  // How far its points reach from the knuckle.
  // Per finger: its plane's angle at both ends of a path, and their
  // cosines and sines.
  struct Spread {
    float angle[2], cos[2], sin[2];
  };
  std::vector<Spread> spreads_;
  // Each finger's angle at both ends of the path, and their sines and
  // cosines, side by side for SinCos.
  std::vector<float> spread_angle_, spread_sin_, spread_cos_;
  // Per two fingers A, B on the path: the least distance of A's knuckle
  // from B's plane, and the sine of the planes' largest angle; [A *
  // fingers + B], then one for "no planes" whose bound is -infinity.
  std::vector<float> gap_distance_, gap_sine_;
  // The capsules fixed in the palm (the frame of the finger planes): their
  // axes' ends in its x-y plane; their gaps from the fingers' planes start
  // at palm_gaps_, [palm_gaps_ + capsule * fingers + finger].
  struct PalmCapsule {
    float ax, ay, bx, by;
  };
  std::vector<PalmCapsule> palm_capsules_;
  size_t palm_gaps_ = 0;
  // Per capsule pair, array by array (the first level runs as vectors
  // across pairs): its two reach_ entries; its fingers' gaps (A's knuckle
  // from B's plane and B's from A's; "no planes" unless on two different
  // planar fingers), their capsules' spans and the radii.
  struct PairConstants {
    std::vector<int> reach_a, reach_b, gap_ab, gap_ba;
    std::vector<float> span_a, span_b, radii;
  };
  PairConstants pair_;
  // The first level of the path being started, per pair: its speed bound,
  // how likely it is to collide (least first) and whether it needs samples.
  std::vector<float> pair_speed_, pair_score_;
  std::vector<int> pair_kept_;   // (Not char: a char store may alias anything.)
  std::vector<int> pair_index_;  // The kept pairs, in order.
  // StartPaths of one path whose ends have the separations g0s, g1s and
  // whose speeds and gaps are set: writes the pairs that need sampling as
  // items of `interval` and returns how many; *probe is the one likeliest
  // to collide.
  size_t KeepPairs(const float* g0s, const float* g1s, float tolerance, int interval, Item* items,
                   size_t* probe);

  const HandModel* model_;
  const CollisionModel* collisions_;
  int pair_count_ = 0;
  // Per capsule and frame it is seen from: (DOF, metres its points can
  // move per DOF unit).
  std::vector<std::vector<Reach>> reach_;
  std::vector<float> reach_speed_;  // A path's V per reach_ entry.
  // And the bound on its points' acceleration, W (2 Vw + V) (W: how far
  // its channels turn; Vw: V with the points' whole distances).
  std::vector<float> reach_accel_;
  // Per path and pair: the deepest sampled separation (-depth) and where.
  std::vector<float> deepest_;
  std::vector<float> deepest_at_;
  std::vector<char> path_found_;            // Per path: a contact was found.
  std::vector<std::pair<int, int>> found_;  // (path, pair) of every contact.
  PoseBatch poses_;
  CapsuleBatch capsules_;
  std::vector<float> separations_;
  std::vector<CapsuleBatch::Test> tests_;
  std::vector<float> midpoint_separations_;
  std::vector<Interval> intervals_, next_intervals_;
  std::vector<Item> items_, next_items_;  // The first item_count_ of items_ are live.
  size_t item_count_ = 0;
  // The eighths of one path: per item, its block test, its separations at
  // k/8 and the least of them.
  std::vector<CapsuleBatch::BlockTest> block_tests_;
  std::vector<float> eighths_;
  std::vector<float> least_;
  std::vector<int> child_;  // Next-level interval of each half, or -1.
  std::vector<Path> one_path_;
  std::vector<std::vector<SweptContact>> one_result_;
  long long poses_evaluated_ = 0;
  std::vector<PairTest>* trace_ = nullptr;
  std::vector<std::pair<Phase, Phase>>* path_trace_ = nullptr;
  bool first_only_ = false;
  bool portable_ = false;
};

// The deepest contact of each pair met while the hand moves from time
// `start` to `end` of `timeline`: every key-to-key stretch swept as above.
// SweptContact::time is when it was deepest, to within the sampling.
std::vector<SweptContact> SweepTimeline(const CollisionModel& collisions, const HandModel& model,
                                        const Timeline& timeline, float start, float end,
                                        float tolerance);

}  // namespace dactyl

#endif  // DACTYL_COLLISION_SRC_TRANSITION_SWEEP_H_
