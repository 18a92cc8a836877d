// SPDX-License-Identifier: MIT
// The swept collision check of one transition, by conservative bounds.
//
// The runtime moves between two keys along a straight line in DOF space
// (pose = a + (b - a) * f; easing changes how fast f grows, never the
// path), so whether a transition collides does not depend on its speed.
// Along that line every capsule point moves, relative to the lowest node
// above both capsules of a pair (the palm for two fingers, the finger for
// two of its own segments, the forearm for the forearm and a finger), at
// most V = sum over the DOFs between of |b - a| * (the distance from that
// joint to the point): a bound from the model's lengths alone. A node's
// last channel turns about an axis of the node's final frame, which that
// turn leaves in place, so for it the point's distance from that axis is
// enough (the thumb's turn about its own length moves its points only by
// how far they are bent off it). Two capsules'
// separation g (axis distance minus radii) therefore changes at most
// V_a + V_b per unit of f, and between two samples g_0, g_1 a distance h
// apart it stays above (g_0 + g_1 - h (V_a + V_b)) / 2.
//
// The sweep starts from the separations of every pair at both ends (a
// SweepEnd, computed once per phase and reused by every path that starts or
// ends there), then halves, pair by pair, only the intervals where that
// bound dips below -tolerance, until it proves the pair free or the
// interval is so short that a penetration could exceed the samples' by at
// most kMaxHiddenPenetration. So a contact deeper than tolerance +
// kMaxHiddenPenetration (2 mm with the default 1 mm tolerance) is never
// missed, at any speed. The first three levels are done at once: a path's
// seven points k/8 are one block of eight poses, so each pair still to be
// proven is one vector test without gathering, and the halving's decisions
// are then made from those values (an eighth is refined only where its
// quarter, half and the whole path could not be cleared). Deeper levels'
// midpoints are computed together, eight poses a vector
// (batch_kinematics.h).
//
// From the fourth level on, a second bound joins the speed bound: the
// curvature of the separation. For two fixed material points of the
// capsules' axes, r their difference and phi = |r|, phi'' = (|r'|^2 -
// phi'^2) / phi + r . r'' / phi <= V^2 / delta + A, where V = V_a + V_b,
// delta is a lower bound on the axis distance over the interval (the speed
// bound's, plus the radii) and A bounds |r''|. Each point is moved by a
// chain of rotations whose angles move linearly, so (summing over the
// chain: the turning axes and the joints' own motion, each at most W
// times the point's whole distance from the joint, and the point's motion
// about each joint, at most V) its acceleration is at most W (2 Vw + V),
// W the sum of the chain's |angle moves| and Vw the speed bound with
// whole distances: A = W_a (2 Vw_a + V_a) + W_b (2 Vw_b + V_b). The axis distance is
// the least of such phi, each below its chord by at most K u (h - u) / 2
// (K = V^2 / delta + A, u from an end), so on an interval h long the
// separation stays above min(g_0, g_1) - K h^2 / 8. For touching fingers
// that dips about a third as far as the speed bound's h V / 2 at h = 1/16,
// and less the shorter the interval, so contacts are proven free, or
// bounded to kMaxHiddenPenetration, up to two levels sooner.
//
// Before any halving, a pair of fingers is also tried against a bound of
// their own: a finger whose knuckle turns about the palm's normal and then
// only flexes (every joint after it a hinge about the same axis) keeps all
// its points in one plane through its knuckle, which turns only with the
// knuckle's spread. A point of finger A at most U_A from A's knuckle lies at
// least |D| - U_A |sin(phi_B - phi_A)| from finger B's plane (D: A's knuckle
// from B's plane), and so from every point of B; both spreads move linearly
// along the path, so the least of that bound over the path comes from its
// ends. Where it keeps the capsules apart, the pair needs no sample at all
// however far the fingers flex: the neighbours that curl together. The
// capsules fixed in the palm get the same bound against each finger: their
// axis's least distance from the finger's plane, from its two ends at the
// path's two ends (0 unless all four lie on one side and the plane turns
// less than half a turn).
#ifndef DACTYL_TRANSITION_SWEEP_H_
#define DACTYL_TRANSITION_SWEEP_H_

#include <limits>
#include <utility>
#include <vector>

#include "dactyl/batch_kinematics.h"
#include "dactyl/collision.h"
#include "dactyl/hand_model.h"
#include "dactyl/phase.h"
#include "dactyl/progress.h"
#include "dactyl/timeline.h"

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
  void Sweep(const SweepEnd& a, const SweepEnd& b, float tolerance,
             std::vector<SweptContact>* out);
  void Sweep(const Phase& a, const Phase& b, float tolerance,
             std::vector<SweptContact>* out) {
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
                 std::vector<std::vector<SweptContact>>* out,
                 const ProgressHook& progress = {});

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
  void HandOn(int* child, const Interval& span, const Item& item, float g0, float g1,
              size_t* next);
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
  std::vector<int> pair_kept_;  // (Not char: a char store may alias anything.)
  std::vector<int> pair_index_;  // The kept pairs, in order.
  // StartPaths of one path whose ends have the separations g0s, g1s and
  // whose speeds and gaps are set: writes the pairs that need sampling as
  // items of `interval` and returns how many; *probe is the one likeliest
  // to collide.
  size_t KeepPairs(const float* g0s, const float* g1s, float tolerance, int interval,
                   Item* items, size_t* probe);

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
  std::vector<char> path_found_;             // Per path: a contact was found.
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
  std::vector<int> child_;    // Next-level interval of each half, or -1.
  std::vector<Path> one_path_;
  std::vector<std::vector<SweptContact>> one_result_;
  long long poses_evaluated_ = 0;
  std::vector<PairTest>* trace_ = nullptr;
  bool first_only_ = false;
  bool portable_ = false;
};

// The deepest contact of each pair met while the hand moves from time
// `start` to `end` of `timeline`: every key-to-key stretch swept as above.
// SweptContact::time is when it was deepest, to within the sampling.
std::vector<SweptContact> SweepTimeline(const CollisionModel& collisions,
                                        const HandModel& model,
                                        const Timeline& timeline, float start,
                                        float end, float tolerance);

}  // namespace dactyl

#endif  // DACTYL_TRANSITION_SWEEP_H_
