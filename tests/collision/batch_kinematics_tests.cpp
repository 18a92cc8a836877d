// SPDX-License-Identifier: MIT
#include "batch_kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/model/forward_kinematics.h"
#include "naive_forward_kinematics.h"
#include "random_poses.h"
#include "test_util.h"

namespace dactyl {
namespace {

using testing::BatchOf;
using testing::RandomPoses;

class BatchKinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override { model_ = testing::LoadBundledHand(); }
  void ExpectAgreesWithNaive(const std::vector<Phase>& poses, bool portable) {
    const PoseBatch batch = BatchOf(poses);
    TransformBatch out;
    ASSERT_TRUE(ComputeForwardKinematicsBatch(model_, batch, &out, portable));
    ASSERT_EQ(out.size(), static_cast<int>(poses.size()));
    std::vector<glm::mat4> naive;
    for (size_t i = 0; i < poses.size(); ++i) {
      testing::NaiveForwardKinematics(model_, poses[i], &naive);
      for (int n = 0; n < model_.node_count(); ++n) {
        ASSERT_LT(testing::MaxDifference(out.Get(static_cast<int>(i), n), naive[n]), 1e-5f)
            << "pose " << i << " node " << model_.nodes()[n].name;
      }
    }
  }
  HandModel model_;
};

TEST_F(BatchKinematicsTest, AgreesWithTheNaiveFkOnRandomPoses) {
  // 2,003 poses: the last block is partly padding.
  ExpectAgreesWithNaive(RandomPoses(2003, 11), false);
}

TEST_F(BatchKinematicsTest, PortableKernelAgreesWithTheNaiveFk) {
  ExpectAgreesWithNaive(RandomPoses(203, 12), true);
}

TEST_F(BatchKinematicsTest, AnglesBeyondHalfATurnTakeTheGeneralSineAndAgree) {
  std::vector<Phase> poses = RandomPoses(40, 13);
  poses[3][Dof::kHandY] = 270;     // Beyond +-pi: the block takes the general
  poses[17][Dof::kWristZ] = -200;  // path; other blocks the short one.
  ExpectAgreesWithNaive(poses, false);
  ExpectAgreesWithNaive(poses, true);
}

TEST_F(BatchKinematicsTest, CapsuleEndsMatchTheOnePoseFk) {
  const CollisionModel collisions(model_);
  const std::vector<Phase> poses = RandomPoses(21, 14);
  const PoseBatch batch = BatchOf(poses);
  CapsuleBatch capsules(collisions);
  ASSERT_TRUE(capsules.Compute(model_, batch));
  TransformBatch transforms;
  ASSERT_TRUE(ComputeForwardKinematicsBatch(model_, batch, &transforms));
  CapsuleBatch from_transforms(collisions);
  from_transforms.Compute(transforms);
  std::vector<Transform> nodes(model_.node_count());
  for (int i = 0; i < 21; ++i) {
    ComputeForwardKinematics(model_, poses[i], nodes.data(), model_.node_count());
    for (size_t c = 0; c < collisions.capsules().size(); ++c) {
      const CollisionCapsule& cap = collisions.capsules()[c];
      for (int e = 0; e < 2; ++e) {
        const Vec3 want = nodes[cap.node].Apply(e == 0 ? cap.a : cap.b);
        for (const CapsuleBatch* b : {&capsules, &from_transforms}) {
          const Vec3 got = b->End(i, static_cast<int>(c), e);
          ASSERT_NEAR(got.x, want.x, 1e-5f);
          ASSERT_NEAR(got.y, want.y, 1e-5f);
          ASSERT_NEAR(got.z, want.z, 1e-5f);
        }
      }
    }
  }
}

TEST_F(BatchKinematicsTest, SimdSeparationsMatchTheScalarDistanceOnEveryPair) {
  const CollisionModel collisions(model_);
  const std::vector<Phase> poses = RandomPoses(37, 15);
  const PoseBatch batch = BatchOf(poses);
  CapsuleBatch capsules(collisions);
  ASSERT_TRUE(capsules.Compute(model_, batch));
  std::vector<float> all(static_cast<size_t>(collisions.pair_count()) * capsules.stride());
  capsules.PairSeparations(all.data());
  for (int p = 0; p < collisions.pair_count(); ++p) {
    const auto [a, b] = collisions.pairs()[p];
    const float radii = collisions.capsules()[a].radius + collisions.capsules()[b].radius;
    for (int i = 0; i < 37; ++i) {
      const float want =
          std::sqrt(SegmentDistanceSquared(capsules.End(i, a, 0), capsules.End(i, a, 1),
                                           capsules.End(i, b, 0), capsules.End(i, b, 1))) -
          radii;
      ASSERT_NEAR(all[static_cast<size_t>(p) * capsules.stride() + i], want, 2e-6f)
          << "pair " << p << " pose " << i;
      ASSERT_NEAR(capsules.Separation(i, a, b), want, 1e-7f);
    }
  }
}

// Block tests give each pair's separations at the eight poses of its block
// and their least; with a threshold they stop right after the first test
// below it, whatever the count (odd or even) and wherever that test is.
TEST_F(BatchKinematicsTest, BlockSeparationsGiveEachPairAtTheEightPosesOfItsBlock) {
  const CollisionModel collisions(model_);
  const PoseBatch batch = BatchOf(RandomPoses(24, 16));  // Three blocks.
  CapsuleBatch capsules(collisions);
  ASSERT_TRUE(capsules.Compute(model_, batch));
  std::vector<CapsuleBatch::BlockTest> tests;
  for (int p = 0; p < collisions.pair_count(); p += 7) {
    tests.push_back({p % 3, collisions.pairs()[p].first, collisions.pairs()[p].second});
  }
  std::vector<float> out(tests.size() * kBatchLanes);
  const int count = static_cast<int>(tests.size());
  std::vector<float> lanes_least(tests.size());
  EXPECT_EQ(capsules.BlockSeparations(tests.data(), count, out.data(), lanes_least.data()), count);
  std::vector<float> least(tests.size(), 1e9f);  // Per test, over its lanes.
  for (size_t t = 0; t < tests.size(); ++t) {
    for (int lane = 0; lane < kBatchLanes; ++lane) {
      const int pose = tests[t].block * kBatchLanes + lane;
      ASSERT_NEAR(out[t * kBatchLanes + lane], capsules.Separation(pose, tests[t].a, tests[t].b),
                  2e-6f)
          << "test " << t << " lane " << lane;
      least[t] = std::min(least[t], out[t * kBatchLanes + lane]);
    }
    EXPECT_EQ(lanes_least[t], least[t]) << "test " << t;
  }
  // With a threshold between the least and the second least of all, the
  // tests stop right after the one with the least, and nothing after it is
  // written: that test put at every place of every count from 1 up.
  const int m = static_cast<int>(std::min_element(least.begin(), least.end()) - least.begin());
  std::vector<float> others = least;
  others.erase(others.begin() + m);
  const float second = *std::min_element(others.begin(), others.end());
  ASSERT_LT(least[m], second);
  const float threshold = (least[m] + second) / 2;
  for (int n = 1; n <= count; ++n) {
    for (int at = 0; at < n; ++at) {
      std::vector<CapsuleBatch::BlockTest> order = tests;
      order.erase(order.begin() + m);
      order.insert(order.begin() + at, tests[m]);
      std::vector<float> whole(out.size()), stopped(out.size(), 123.f);
      capsules.BlockSeparations(order.data(), n, whole.data());
      ASSERT_EQ(capsules.BlockSeparations(order.data(), n, stopped.data(), nullptr, threshold),
                at + 1)
          << n << " tests, the least at " << at;
      for (size_t i = 0; i < static_cast<size_t>(n) * kBatchLanes; ++i) {
        ASSERT_EQ(stopped[i], i < static_cast<size_t>(at + 1) * kBatchLanes ? whole[i] : 123.f)
            << n << " tests, the least at " << at << ", value " << i;
      }
    }
  }
}

// Segment distances with known answers, scalar and SIMD.
TEST(SegmentDistanceTest, KnownCases) {
  struct Case {
    Vec3 p1, q1, p2, q2;
    float distance;
  };
  const Case cases[] = {
      {{0, 0, 0}, {0, 1, 0}, {0.01f, 0, 0}, {0.01f, 1, 0}, 0.01f},            // Parallel.
      {{0, 0, 0}, {0, 1, 0}, {-1, 0.5f, 0.003f}, {1, 0.5f, 0.003f}, 0.003f},  // Crossing.
      {{0, 0, 0}, {0, 1, 0}, {0, 1.02f, 0}, {0, 2, 0}, 0.02f},                // End to end.
      {{0, 0, 0}, {0, 1, 0}, {0.5f, 0.3f, 0.04f}, {0.5f, 0.3f, 0.04f}, std::sqrt(0.25f + 0.0016f)},
      {{0, 0, 0}, {1, 0, 0}, {0.2f, -0.5f, 0}, {0.2f, 0.5f, 0}, 0},  // Through.
      // Nearly parallel (1e-5 m of skew over 20 mm), the closest pair at
      // one end: found by the FCL comparison, where treating them as
      // parallel gave 10 um too much.
      {{0, 0.254f, 0},
       {0, 0.3173f, 0},
       {-0.0175f, 0.314851224f, 0.0642877668f},
       {-0.0175f, 0.29465124f, 0.0642987117f},
       0.06662700f},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(std::sqrt(SegmentDistanceSquared(c.p1, c.q1, c.p2, c.q2)), c.distance, 1e-6f);
    EXPECT_NEAR(std::sqrt(SegmentDistanceSquared(c.p2, c.q2, c.p1, c.q1)), c.distance, 1e-6f);
    float simd[2];
    const Vec3 p1[2] = {c.p1, c.p2}, q1[2] = {c.q1, c.q2};
    const Vec3 p2[2] = {c.p2, c.p1}, q2[2] = {c.q2, c.q1};
    SegmentDistances(p1, q1, p2, q2, 2, simd);
    EXPECT_NEAR(simd[0], c.distance, 1e-6f);
    EXPECT_NEAR(simd[1], c.distance, 1e-6f);
  }
}

}  // namespace
}  // namespace dactyl
