// SPDX-License-Identifier: MIT
#include "dactyl/collision/collision.h"
#include "transition_sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/collision/release_tuning.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/speller.h"
#include "random_poses.h"
#include "sweep_refinement.h"
#include "test_util.h"

namespace dactyl {
namespace {

class CollisionTest : public ::testing::Test {
 protected:
  void SetUp() override { model_ = testing::LoadBundledHand(); }
  std::vector<Contact> Check(const Phase& p, float tolerance = kDefaultCollisionTolerance) {
    std::vector<Transform> nodes(model_.node_count());
    ComputeForwardKinematics(model_, p, nodes.data(), model_.node_count());
    std::vector<Contact> contacts;
    CollisionModel(model_).Check(nodes.data(), tolerance, &contacts);
    return contacts;
  }
  std::string Names(const Contact& c) {
    const CollisionModel collisions(model_);
    return DescribeContact(collisions, c);
  }
  HandModel model_;
};

TEST_F(CollisionTest, EverySegmentHasACapsuleThePalmSevenAndTheForearmTwo) {
  const CollisionModel c(model_);
  // 15 digit segments; the forearm's two side by side; the palm's one over
  // each metacarpal and one between each two.
  ASSERT_EQ(c.capsules().size(), 15u + 2u + 7u);
  EXPECT_EQ(c.capsules()[0].name, "forearm (radial)");
  EXPECT_EQ(c.capsules()[1].name, "forearm (ulnar)");
  EXPECT_EQ(c.capsules()[2].name, "palm (index)");
  EXPECT_EQ(c.capsules()[3].name, "palm (index-middle)");
  EXPECT_EQ(c.capsules()[8].name, "palm (pinky)");
  // The palm's capsules overlap enough that its skin has no valleys deeper
  // than 1.3 mm between them (docs/hand-meshes.md).
  for (int k = 2; k + 1 <= 8; ++k) {
    const CollisionCapsule& a = c.capsules()[k];
    const CollisionCapsule& b = c.capsules()[k + 1];
    const float half_gap = std::abs(a.b.x - b.b.x) / 2;
    const float valley = a.radius - std::sqrt(a.radius * a.radius - half_gap * half_gap);
    EXPECT_LT(valley, 0.0013f) << a.name << " / " << b.name;
  }
  EXPECT_GT(c.pair_count(), 140);
}

TEST_F(CollisionTest, TheRestPoseIsFree) { EXPECT_TRUE(Check({}).empty()); }

TEST_F(CollisionTest, FingersCrossedThroughEachOtherCollide) {
  Phase p;
  p[Dof::kIndex1z] = -20;  // The index swings into the middle finger.
  p[Dof::kMiddle1z] = 15;
  const std::vector<Contact> contacts = Check(p);
  ASSERT_FALSE(contacts.empty());
  EXPECT_NE(Names(contacts[0]).find("index"), std::string::npos);
  EXPECT_NE(Names(contacts[0]).find("middle"), std::string::npos);
  EXPECT_GT(contacts[0].depth, 0.005f);
}

TEST_F(CollisionTest, AFingertipPressedIntoThePalmCollides) {
  Phase p;
  p[Dof::kMiddle1x] = 100;
  p[Dof::kMiddle2x] = 110;
  bool palm = false;
  for (const Contact& c : Check(p)) palm |= Names(c).find("palm") != std::string::npos;
  EXPECT_TRUE(palm);
}

TEST_F(CollisionTest, ToleranceAllowsContact) {
  Phase p;
  p[Dof::kIndex1z] = -20;
  p[Dof::kMiddle1z] = 15;
  const std::vector<Contact> all = Check(p);
  ASSERT_FALSE(all.empty());
  const float depth = all[0].depth;  // The deepest.
  for (const Contact& c : Check(p, depth + 0.0005f)) ADD_FAILURE() << Names(c);
}

TEST_F(CollisionTest, TheSweepCatchesAPassThroughThatTheEndsDoNotShow) {
  // The index swings from one side of the middle finger to the other: both
  // ends are free, the middle of the motion is not.
  Alphabet a;
  Letter from{"P1", "P1.xml", {}, true}, to{"P2", "P2.xml", {}, true};
  Phase left, right;
  left[Dof::kIndex1z] = 25;
  left[Dof::kMiddle1x] = 90;  // The middle finger curled out of the way...
  right[Dof::kIndex1z] = 25;
  // ...straightens while the index crosses over it.
  right[Dof::kIndex1z] = -20;
  right[Dof::kMiddle1z] = 15;
  right[Dof::kIndex1x] = 60;
  from.gesture.phases = {left, left};
  to.gesture.phases = {right, right};
  a.letters = {from, to};
  SpellOptions direct;
  direct.releases = SpellOptions::Releases::kAlwaysSkip;
  const Timeline t = SpellLetters({0, 0}, a, direct).timeline;
  const CollisionModel collisions(model_);
  EXPECT_TRUE(
      SweepTimeline(collisions, model_, t, 0, t.Duration(), kDefaultCollisionTolerance).empty());
  // A fast crossing: free at both ends, through each other between. The
  // index whirls past the middle finger spread into its way.
  Phase a_side, b_side;
  a_side[Dof::kMiddle1z] = 20;
  a_side[Dof::kIndex1z] = -5;
  a_side[Dof::kIndex1x] = -60;
  b_side = a_side;
  b_side[Dof::kIndex1x] = 280;  // A whole turn past -80.
  ASSERT_TRUE(Check(a_side).empty());
  ASSERT_TRUE(Check(b_side).empty());
  a.letters[0].gesture.phases = {a_side, a_side};
  a.letters[1].gesture.phases = {b_side, b_side};
  a.timing.rotation_speed = 40000;  // Too fast for a fixed 60 Hz sampling.
  a.timing.min_transition = 0.001f;
  const Timeline fast = SpellLetters({0, 1}, a, direct).timeline;
  const std::vector<SweptContact> hits =
      SweepTimeline(collisions, model_, fast, fast.letters[0].hold_end, fast.letters[1].hold_start,
                    kDefaultCollisionTolerance);
  ASSERT_FALSE(hits.empty());
  EXPECT_NE(Names(hits[0].contact).find("index"), std::string::npos);
  EXPECT_GT(hits[0].time, fast.letters[0].hold_end);
  EXPECT_LT(hits[0].time, fast.letters[1].hold_start);
  EXPECT_GT(fast.letters[1].hold_start - fast.letters[0].hold_end, 0.f);
  EXPECT_LT(fast.letters[1].hold_start - fast.letters[0].hold_end, 1.f / 60);
}

TEST_F(CollisionTest, HoldCheckNamesTheLetterAndTheParts) {
  Alphabet a = testing::LoadFixture();
  Phase crossed;
  crossed[Dof::kIndex1z] = -20;
  crossed[Dof::kMiddle1z] = 15;
  a.letters[0].gesture.phases = {crossed, Phase{}};
  const Problems p = CheckHoldCollisions(a, model_, "fx");
  ASSERT_FALSE(p.empty());
  EXPECT_NE(
      p[0].ToString().find("fx/A.xml: warning: hold phase: parts pass through each other: index_"),
      std::string::npos)
      << p.ToString();
}

TEST_F(CollisionTest, PhaseCheckSweepsThePathsInsideAGesture) {
  // Both phases free, the way between them not: the index whirls past the
  // middle finger spread into its way (as in the fast crossing above).
  Alphabet a = testing::LoadFixture();
  Phase from, to;
  from[Dof::kMiddle1z] = 20;
  from[Dof::kIndex1z] = -5;
  from[Dof::kIndex1x] = -60;
  to = from;
  to[Dof::kIndex1x] = 280;
  a.letters.resize(1);  // The fixture's other letters are not collision-free.
  a.letters[0].gesture.phases = {from, to, to};
  const Problems p = CheckPhaseCollisions(a, model_, "fx");
  ASSERT_EQ(p.size(), 1u) << p.ToString();
  EXPECT_NE(p[0].ToString().find("fx/A.xml: warning: phase 1 -> hold phase: parts pass through "
                                 "each other on the way: "),
            std::string::npos)
      << p.ToString();
  EXPECT_TRUE(CheckHoldCollisions(a, model_, "fx").empty());
  // Without the whirl the letter is clean.
  a.letters[0].gesture.phases = {from, from, from};
  EXPECT_TRUE(CheckPhaseCollisions(a, model_, "fx").empty());
}

}  // namespace
}  // namespace dactyl

namespace dactyl {
namespace {

// The sweep against brute force: on random paths between collision-free
// poses, every pair that a dense sampling (4,000 poses a path) finds
// deeper than tolerance + kMaxHiddenPenetration is reported, and what is
// reported is real (a sampled pose of the path at that depth).
// Many paths swept together give what each gives alone: the same
// contacts, depths and places, with and without stopping at the first.
TEST_F(CollisionTest, SweepingManyPathsAtOnceChangesNothing) {
  const Alphabet a = testing::LoadFixture();
  const CollisionModel collisions(model_);
  for (bool first_only : {false, true}) {
    TransitionSweeper alone(model_, collisions), together(model_, collisions);
    alone.set_first_contact_only(first_only);
    together.set_first_contact_only(first_only);
    std::vector<SweepEnd> holds, firsts;
    for (const Letter& l : a.letters) {
      holds.push_back(together.Prepare(l.gesture.Hold()));
      firsts.push_back(together.Prepare(l.gesture.phases.front()));
    }
    std::vector<TransitionSweeper::Path> paths;
    for (size_t i = 0; i < holds.size(); ++i) {
      for (size_t k = 0; k < firsts.size(); ++k) paths.push_back({&holds[i], &firsts[k]});
    }
    std::vector<std::vector<SweptContact>> many;
    together.SweepMany(paths, kDefaultCollisionTolerance, &many);
    ASSERT_EQ(many.size(), paths.size());
    int colliding = 0;
    std::vector<SweptContact> one;
    for (size_t p = 0; p < paths.size(); ++p) {
      alone.Sweep(*paths[p].from, *paths[p].to, kDefaultCollisionTolerance, &one);
      colliding += !one.empty();
      ASSERT_EQ(many[p].size(), one.size()) << "path " << p;
      for (size_t c = 0; c < one.size(); ++c) {
        EXPECT_EQ(many[p][c].contact.capsule_a, one[c].contact.capsule_a);
        EXPECT_EQ(many[p][c].contact.capsule_b, one[c].contact.capsule_b);
        EXPECT_EQ(many[p][c].contact.depth, one[c].contact.depth);
        EXPECT_EQ(many[p][c].time, one[c].time);
      }
    }
    EXPECT_GT(colliding, 10);  // The fixture's paths are not all free.
  }
}

// fn(name, from, to) for each path of the suggestion of the bundled
// international alphabet: every hold and release to every first phase.
template <typename Fn>
void ForEachSuggestionPath(Fn fn) {
  const Result<Alphabet> loaded = LoadAlphabet(testing::SourcePath("alphabets/international"));
  ASSERT_TRUE(loaded.ok()) << loaded.problems.ToString();
  for (const Letter& from : loaded.value->letters) {
    for (const Phase* start : {&from.gesture.Hold(), &from.gesture.Release()}) {
      for (const Letter& to : loaded.value->letters) {
        fn(from.name + " -> " + to.name, *start, to.gesture.phases.front());
      }
    }
  }
}

// The contact of `contacts` between the same two capsules as `c`, or null.
const SweptContact* SamePair(const std::vector<SweptContact>& contacts, const SweptContact& c) {
  for (const SweptContact& d : contacts) {
    if (d.contact.capsule_a == c.contact.capsule_a && d.contact.capsule_b == c.contact.capsule_b) {
      return &d;
    }
  }
  return nullptr;
}

// Stopping at the first contact answers whether a path collides exactly
// as the whole sweep does, on the bundled alphabet's suggestion paths
// (holds and releases to first phases); what it reports is one of the
// whole sweep's contacts, no deeper than that pair's deepest, and it
// makes fewer pair tests.
TEST_F(CollisionTest, StoppingAtTheFirstContactFindsTheSameCollidingPaths) {
  const CollisionModel collisions(model_);
  TransitionSweeper whole(model_, collisions), first(model_, collisions);
  first.set_first_contact_only(true);
  std::vector<TransitionSweeper::PairTest> whole_tests, first_tests;
  whole.set_trace(&whole_tests);
  first.set_trace(&first_tests);
  std::vector<SweptContact> all, one;
  int colliding = 0;
  ForEachSuggestionPath([&](const std::string& name, const Phase& from, const Phase& to) {
    whole.Sweep(from, to, kDefaultCollisionTolerance, &all);
    first.Sweep(from, to, kDefaultCollisionTolerance, &one);
    ASSERT_EQ(all.empty(), one.empty()) << name;
    colliding += !all.empty();
    for (const SweptContact& c : one) {
      const SweptContact* deepest = SamePair(all, c);
      ASSERT_NE(deepest, nullptr) << name;
      EXPECT_LE(c.contact.depth, deepest->contact.depth + 1e-6f);
    }
  });
  EXPECT_GT(colliding, 300);
  // 69 % of the whole sweep's tests; 92 % when only the deeper levels stop.
  EXPECT_LT(first_tests.size(), whole_tests.size() * 3 / 4)
      << first_tests.size() << " of " << whole_tests.size();
}

// The baseline x86-64 kernels (FK, pair tests, the first level), which
// CPUs without AVX2 run, sweep as the AVX2 ones do: on every path of the
// international alphabet's suggestion, the same pairs collide, as deep to
// within rounding, after the same samples but for a few at the bounds' edge
// (none here: 500,790 tests each). It fails when the portable first level
// drops every seventh pair.
TEST_F(CollisionTest, ThePortableKernelsSweepAsTheDefaultOnes) {
  const CollisionModel collisions(model_);
  TransitionSweeper fast(model_, collisions), portable(model_, collisions);
  portable.set_portable(true);
  std::vector<TransitionSweeper::PairTest> fast_tests, portable_tests;
  fast.set_trace(&fast_tests);
  portable.set_trace(&portable_tests);
  std::vector<SweptContact> want, got;
  int contacts = 0;
  ForEachSuggestionPath([&](const std::string& name, const Phase& from, const Phase& to) {
    fast.Sweep(from, to, kDefaultCollisionTolerance, &want);
    portable.Sweep(from, to, kDefaultCollisionTolerance, &got);
    ASSERT_EQ(got.size(), want.size()) << name;
    for (const SweptContact& c : want) {
      const SweptContact* same = SamePair(got, c);
      ASSERT_NE(same, nullptr) << name;
      EXPECT_NEAR(same->contact.depth, c.contact.depth, 1e-5f);
    }
    contacts += static_cast<int>(want.size());
  });
  EXPECT_GT(contacts, 300);
  const double tests = static_cast<double>(fast_tests.size());
  EXPECT_NEAR(static_cast<double>(portable_tests.size()), tests, tests * 1e-3);
}

// The finger-plane bound is a true lower bound: on random paths (random
// spreads and flexions; half of them with two fingers spread toward each
// other, a quarter with the fingers curled over the palm and spread past
// their limits), every pair of capsules on two fingers, or of a palm
// capsule and a finger, is never closer at any of 201 samples than
// PlaneBound says; and it does prove pairs free, else it would save
// nothing. (It fails when a palm capsule whose axis crosses a finger's
// plane keeps the distance of its nearer end, or when a plane that turns
// more than half a turn is taken for one that stays on a side.)
TEST_F(CollisionTest, ThePlaneBoundNeverExceedsTheSeparation) {
  const CollisionModel collisions(model_);
  TransitionSweeper sweeper(model_, collisions);
  std::mt19937 rng(5);
  CapsuleBatch capsules(collisions);
  int bounded = 0, proven_apart = 0;
  for (int path = 0; path < 300; ++path) {
    Phase a, b;
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      a[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
      b[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
    }
    if (path % 2 == 0) {  // Ring and little finger spread toward each other.
      a[Dof::kRing1z] = GetDofInfo(static_cast<int>(Dof::kRing1z)).min;
      b[Dof::kPinky1z] = GetDofInfo(static_cast<int>(Dof::kPinky1z)).max;
    } else if (path % 4 == 1) {
      // Fingers curled over the palm and spread far past their limits:
      // their planes cross the palm's other capsules.
      std::uniform_real_distribution<float> spread(-100, 100), flex(40, 110);
      for (Dof d : {Dof::kIndex1z, Dof::kMiddle1z, Dof::kRing1z, Dof::kPinky1z}) {
        a[d] = spread(rng);
        b[d] = spread(rng);
      }
      for (Dof d : {Dof::kIndex1x, Dof::kIndex2x, Dof::kMiddle1x, Dof::kMiddle2x, Dof::kRing1x,
                    Dof::kRing2x, Dof::kPinky1x, Dof::kPinky2x}) {
        a[d] = flex(rng);
        b[d] = flex(rng);
      }
      if (path % 8 == 5) {
        // One finger's plane turns more than half a turn, crossing the palm
        // twice: the ends alone would show it on one side. Curled past its
        // limits, it passes through the palm's capsules on the way.
        const Dof spreads[] = {Dof::kIndex1z, Dof::kMiddle1z, Dof::kRing1z, Dof::kPinky1z};
        const int finger = path / 8 % 4;
        const Dof d = spreads[finger];
        const float way = path / 32 % 2 == 0 ? 1.f : -1.f;
        a[d] = -20 * way;
        b[d] = 200 * way;
        const Dof mcp = static_cast<Dof>(static_cast<int>(d) + 1);
        const Dof pip = static_cast<Dof>(static_cast<int>(d) + 2);
        a[mcp] = b[mcp] = 140;
        a[pip] = b[pip] = 80;
      }
    }
    capsules.Compute(model_, testing::BatchAlong(a, b, 201));
    for (int pair = 0; pair < collisions.pair_count(); ++pair) {
      const float bound = sweeper.PlaneBound(pair, a, b);
      if (bound == -std::numeric_limits<float>::infinity()) continue;
      ++bounded;
      proven_apart += bound >= -kDefaultCollisionTolerance;
      const auto [ca, cb] = collisions.pairs()[pair];
      for (int i = 0; i <= 200; ++i) {
        ASSERT_GE(capsules.Separation(i, ca, cb), bound - 1e-5f)
            << "path " << path << " at " << i / 200.f << ": " << collisions.capsules()[ca].name
            << " / " << collisions.capsules()[cb].name;
      }
    }
  }
  EXPECT_GT(bounded, 0);
  EXPECT_GT(proven_apart, bounded / 20);
}

// The speed bound (transition_sweep.h): between two samples a distance h
// apart, no pair's separation changes by more than h (V_a + V_b), checked
// between 201 samples of 300 paths, every pair at once: random ones, and
// ones that turn the bent thumb at its CMC joint, one channel over its
// range (the last, about the thumb's own axis, moves points only by their
// distance from that axis).
TEST_F(CollisionTest, TheSpeedBoundNeverExceedsTheSeparationsChange) {
  const CollisionModel collisions(model_);
  TransitionSweeper sweeper(model_, collisions);
  CapsuleBatch capsules(collisions);
  std::mt19937 rng(9);
  float closest = 0;  // The largest change met, as a share of its bound.
  for (int path = 0; path < 300; ++path) {
    std::vector<Phase> ends = testing::RandomPoses(2, 2000 + path);
    Phase& a = ends[0];
    Phase& b = ends[1];
    if (path % 2 == 1) {  // One of the thumb's CMC channels over its range, the thumb bent.
      const Dof cmc[] = {Dof::kThumb1y, Dof::kThumb1z, Dof::kThumb1x};
      const int d = static_cast<int>(cmc[path / 2 % 3]);
      b = a;
      a[d] = GetDofInfo(d).min;
      b[d] = GetDofInfo(d).max;
      a[Dof::kThumb2x] = b[Dof::kThumb2x] = std::uniform_real_distribution<float>(
          0, GetDofInfo(static_cast<int>(Dof::kThumb2x)).max)(rng);
    }
    capsules.Compute(model_, testing::BatchAlong(a, b, 201));
    for (int pair = 0; pair < collisions.pair_count(); ++pair) {
      const auto [ca, cb] = collisions.pairs()[pair];
      const float step = sweeper.Motion(pair, a, b).speed / 200;
      for (int i = 0; i < 200; ++i) {
        const float change =
            std::fabs(capsules.Separation(i + 1, ca, cb) - capsules.Separation(i, ca, cb));
        ASSERT_LE(change, step + 1e-5f)
            << "path " << path << " at " << i / 200.f << ": " << collisions.capsules()[ca].name
            << " / " << collisions.capsules()[cb].name;
        if (step > 1e-4f) closest = std::max(closest, change / step);
      }
    }
  }
  std::printf("the largest change met is %.2f of its bound\n", closest);
}

// The curvature bound (transition_sweep.h): on an interval h long, a
// pair's separation stays above the lesser of its ends' less
// internal::CurvatureDip, checked at 33 points of an interval of each of
// 500 paths (random ones, whirls, one DOF over its whole range), every
// pair at once. It fails without the acceleration term A (14 of the
// pairs' intervals dip below the bound without it).
TEST_F(CollisionTest, TheCurvatureBoundNeverExceedsTheSeparation) {
  const CollisionModel collisions(model_);
  TransitionSweeper sweeper(model_, collisions);
  CapsuleBatch capsules(collisions);
  std::mt19937 rng(8);
  constexpr int kPoints = 33;
  int bounded = 0, tighter = 0;  // Finite dips; dips below the speed bound's.
  int needs_accel = 0;           // Intervals whose dip exceeds the bound without A.
  float closest = 0;             // The largest dip met, as a share of its bound.
  for (int path = 0; path < 500; ++path) {
    std::vector<Phase> ends = testing::RandomPoses(2, 1000 + path);
    Phase& a = ends[0];
    Phase& b = ends[1];
    float h = 1.f / static_cast<float>(8 << (path % 4));  // 1/8 .. 1/64.
    if (path >= 200 && path < 300) {  // Whirls (as below): the index sweeps past the middle finger.
      a = b = Phase{};
      a[Dof::kMiddle1z] = b[Dof::kMiddle1z] = 20;
      a[Dof::kIndex1z] = b[Dof::kIndex1z] = -5;
      a[Dof::kIndex1x] = std::uniform_real_distribution<float>(-180, 0)(rng);
      b[Dof::kIndex1x] = a[Dof::kIndex1x] + 340;
    } else if (path >= 300) {
      // One DOF over its whole range, the rest still, on intervals 1 .. 1/8
      // long: a joint swinging a segment past another is where the
      // acceleration term A is needed.
      const int d = path % kDofCount;
      b = a;
      a[d] = GetDofInfo(d).min;
      b[d] = GetDofInfo(d).max;
      h = 1.f / static_cast<float>(1 << (path % 4));
    }
    const float f0 = std::uniform_real_distribution<float>(0, 1 - h)(rng);
    Phase p0, p1;
    for (int d = 0; d < kDofCount; ++d) {
      p0[d] = a[d] + (b[d] - a[d]) * f0;
      p1[d] = a[d] + (b[d] - a[d]) * (f0 + h);
    }
    capsules.Compute(model_, testing::BatchAlong(p0, p1, kPoints));
    for (int pair = 0; pair < collisions.pair_count(); ++pair) {
      const auto [ca, cb] = collisions.pairs()[pair];
      const TransitionSweeper::PairMotion m = sweeper.Motion(pair, a, b);
      const float g0 = capsules.Separation(0, ca, cb);
      const float g1 = capsules.Separation(kPoints - 1, ca, cb);
      const float radii = collisions.capsules()[ca].radius + collisions.capsules()[cb].radius;
      const float dip = internal::CurvatureDip(g0, g1, h, m.speed, m.accel, radii);
      if (!std::isfinite(dip)) continue;
      ++bounded;
      tighter += dip < 0.5f * h * m.speed;
      const float bound = std::min(g0, g1) - dip;
      const float without_accel =
          std::min(g0, g1) - internal::CurvatureDip(g0, g1, h, m.speed, 0, radii);
      bool below_without_accel = false;
      for (int i = 1; i < kPoints - 1; ++i) {
        const float g = capsules.Separation(i, ca, cb);
        ASSERT_GE(g, bound - 1e-5f)
            << "path " << path << " at " << f0 + h * i / (kPoints - 1) << ": "
            << collisions.capsules()[ca].name << " / " << collisions.capsules()[cb].name;
        if (dip > 1e-4f) closest = std::max(closest, (std::min(g0, g1) - g) / dip);
        below_without_accel |= g < without_accel - 1e-5f;
      }
      needs_accel += below_without_accel;
    }
  }
  // Meaningful only if the bound often applies and beats the speed bound,
  // and its acceleration term is needed.
  EXPECT_GT(bounded, 500 * collisions.pair_count() / 2);
  EXPECT_GT(tighter, bounded / 4);
  EXPECT_GT(needs_accel, 5);
  std::printf(
      "%d finite curvature bounds, %d tighter than the speed bound, %d below it without A; the "
      "deepest dip met is %.2f of its bound\n",
      bounded, tighter, needs_accel, closest);
}

TEST_F(CollisionTest, TheSweepMissesNothingThatDenseSamplingFinds) {
  const CollisionModel collisions(model_);
  TransitionSweeper sweeper(model_, collisions);
  std::mt19937 rng(21);
  auto random_free_pose = [&] {
    for (;;) {
      Phase p;
      for (int d = 0; d < kDofCount; ++d) {
        const DofInfo& info = GetDofInfo(d);
        p[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
      }
      if (Check(p).empty()) return p;
    }
  };
  const float tolerance = kDefaultCollisionTolerance;
  std::vector<Transform> nodes(model_.node_count());
  std::vector<Contact> contacts;
  std::vector<SweptContact> swept;
  int only_between = 0;     // Paths whose ends are free and middle is not.
  int between_samples = 0;  // Deep contacts that 16 even samples miss.
  for (int path = 0; path < 200; ++path) {
    Phase a = random_free_pose(), b = random_free_pose();
    if (path >= 150) {
      // Whirls: the index turns almost a full circle at its knuckle past a
      // middle finger spread into its way; the crossing is brief and often
      // falls between 16 even samples.
      a = b = Phase{};
      a[Dof::kMiddle1z] = b[Dof::kMiddle1z] = 20;
      a[Dof::kIndex1z] = b[Dof::kIndex1z] = -5;
      a[Dof::kIndex1x] = std::uniform_real_distribution<float>(-180, 0)(rng);
      b[Dof::kIndex1x] = a[Dof::kIndex1x] + 340;
    }
    sweeper.Sweep(a, b, tolerance, &swept);
    std::map<std::pair<int, int>, float> dense, even;
    for (int i = 0; i <= 4000; ++i) {
      Phase p;
      for (int d = 0; d < kDofCount; ++d) p[d] = a[d] + (b[d] - a[d]) * (i / 4000.f);
      ComputeForwardKinematics(model_, p, nodes.data(), model_.node_count());
      collisions.Check(nodes.data(), tolerance, &contacts);
      for (const Contact& c : contacts) {
        float& d = dense[{c.capsule_a, c.capsule_b}];
        d = std::max(d, c.depth);
        if (i % 266 == 0 || i == 4000) even[{c.capsule_a, c.capsule_b}] = c.depth;
      }
    }
    only_between += !dense.empty();
    for (const auto& [pair, depth] : dense) {
      between_samples += depth > tolerance + kMaxHiddenPenetration && !even.count(pair);
    }
    for (const auto& [pair, depth] : dense) {
      if (depth <= tolerance + kMaxHiddenPenetration) continue;
      bool found = false;
      for (const SweptContact& s : swept) {
        found |= s.contact.capsule_a == pair.first && s.contact.capsule_b == pair.second;
      }
      EXPECT_TRUE(found) << "path " << path << ": missed "
                         << Names({pair.first, pair.second, depth});
    }
    for (const SweptContact& s : swept) {
      Phase p;
      for (int d = 0; d < kDofCount; ++d) p[d] = a[d] + (b[d] - a[d]) * s.time;
      ComputeForwardKinematics(model_, p, nodes.data(), model_.node_count());
      collisions.Check(nodes.data(), tolerance, &contacts);
      bool real = false;
      for (const Contact& c : contacts) {
        real |= c.capsule_a == s.contact.capsule_a && c.capsule_b == s.contact.capsule_b &&
                std::fabs(c.depth - s.contact.depth) < 1e-5f;
      }
      EXPECT_TRUE(real) << "path " << path << ": " << Names(s.contact);
    }
  }
  // The test means something only if many paths collide between free ends.
  EXPECT_GE(only_between, 20);
  EXPECT_GE(between_samples, 3);
  // And the sweep is much cheaper than the dense sampling.
  EXPECT_LT(sweeper.poses_evaluated(), 200 * 4001 / 10);
  std::printf(
      "%d paths collide between free ends; %d deep contacts lie between 16 even samples; %lld "
      "poses swept\n",
      only_between, between_samples, sweeper.poses_evaluated());
}

}  // namespace
}  // namespace dactyl

namespace dactyl {
namespace {

// The suggestion's output on the fixture alphabet (10 letters, 100 pairs),
// pinned: a change to the sweep or the capsules that changes any verdict
// shows here. The fixture's A holds its thumb inside the index's base
// (11.7 mm), so everything out of A collides; B -> B is free.
TEST_F(CollisionTest, SuggestionOnTheFixtureAlphabet) {
  const Alphabet a = testing::LoadFixture();
  const std::vector<ReleaseSuggestion> s = SuggestReleases(a, model_);
  ASSERT_EQ(s.size(), 100u);
  int skips = 0, stuck = 0;
  for (const ReleaseSuggestion& r : s) {
    skips += r.skip();
    stuck += r.release_collides;
  }
  EXPECT_EQ(skips, 26);
  EXPECT_EQ(stuck, 74);
  auto pair = [&](const std::string& from, const std::string& to) {
    for (const ReleaseSuggestion& r : s) {
      if (a.letters[r.from].name == from && a.letters[r.to].name == to) return r;
    }
    ADD_FAILURE() << from << " -> " << to;
    return ReleaseSuggestion{};
  };
  const ReleaseSuggestion bb = pair("B", "B");
  EXPECT_TRUE(bb.skip());
  EXPECT_FALSE(bb.release_collides);
  const ReleaseSuggestion ab = pair("A", "B");
  EXPECT_FALSE(ab.skip());
  EXPECT_EQ(Names(ab.direct_worst.contact), "thumb_2 / index_1 11.7 mm");
  EXPECT_TRUE(ab.release_collides);
  EXPECT_FLOAT_EQ(ab.release_worst.time, 0);  // Already in A's hold.
  const ReleaseSuggestion lo = pair("L", "O");
  EXPECT_FALSE(lo.skip());
  EXPECT_FALSE(lo.release_collides);  // The release frees the way.
}

}  // namespace
}  // namespace dactyl

namespace dactyl {
namespace {

// A release that leaves the thumb where X's hold has it, under the hooked index:
// the tuner finds one from which every letter can be reached, moving only
// the thumb and finger DOFs, inside their limits.
TEST_F(CollisionTest, TuningAReleaseFreesTheWayToEveryLetter) {
  Alphabet a = *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
  const int n = a.FindLetter("X");
  Gesture& g = a.letters[n].gesture;
  g.phases.back() = g.Hold();
  const ReleaseTuning t = TuneRelease(a, model_, n, 1500);
  EXPECT_GT(t.stuck_before, 5);
  EXPECT_EQ(t.stuck_after, 0);
  EXPECT_LT(t.depth_after, t.depth_before);
  for (int d = 0; d < kDofCount; ++d) {
    const DofInfo& info = GetDofInfo(d);
    EXPECT_GE(t.release[d], info.min);
    EXPECT_LE(t.release[d], info.max);
    if (d < static_cast<int>(Dof::kThumb1x)) EXPECT_EQ(t.release[d], g.Hold()[d]) << info.name;
  }
  EXPECT_TRUE(Check(t.release).empty());
  // And the suggestion agrees: nothing out of X collides through it now.
  g.phases.back() = t.release;
  for (const ReleaseSuggestion& s : SuggestReleases(a, model_)) {
    if (s.from == n) EXPECT_FALSE(s.release_collides) << a.letters[s.to].name;
  }
}

}  // namespace
}  // namespace dactyl
