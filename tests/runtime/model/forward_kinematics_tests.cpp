// SPDX-License-Identifier: MIT
#include "dactyl/model/forward_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dactyl/model/dof.h"
#include "dactyl/model/skin.h"
#include "naive_forward_kinematics.h"
#include "test_util.h"

namespace dactyl {
namespace {

// Hand length and the Buchholz ratios the bundled model is built from (mm).
constexpr float kHl = 189;
constexpr float kForearm = 240;
constexpr float kTolerance = 0.0002f;  // 0.2 mm: the file rounds to 0.1 mm.

class ForwardKinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    out_.resize(model_.node_count());
  }
  void Pose(const Phase& phase) {
    ASSERT_TRUE(
        ComputeForwardKinematics(model_, phase, out_.data(), static_cast<int>(out_.size())));
  }
  const Transform& Node(const char* name) {
    const int i = model_.FindNode(name);
    EXPECT_GE(i, 0) << name;
    return out_[i];
  }
  // The tip of a segment: its origin plus its length along its own +y.
  Vec3 Tip(const char* name) {
    const int i = model_.FindNode(name);
    return out_[i].Apply({0, model_.nodes()[i].length, 0});
  }
  HandModel model_;
  std::vector<Transform> out_;
};

void ExpectNear(Vec3 actual, Vec3 expected_mm, float tolerance = kTolerance) {
  EXPECT_NEAR(actual.x, expected_mm.x / 1000, tolerance);
  EXPECT_NEAR(actual.y, expected_mm.y / 1000, tolerance);
  EXPECT_NEAR(actual.z, expected_mm.z / 1000, tolerance);
}

TEST_F(ForwardKinematicsTest, ModelHasTheSeventeenNodes) {
  EXPECT_EQ(model_.node_count(), 17);
  EXPECT_EQ(model_.nodes()[0].name, "forearm");
  EXPECT_EQ(model_.nodes()[0].parent, -1);
  for (const char* n : {"palm", "thumb_1", "thumb_2", "thumb_3", "index_1", "index_2", "index_3",
                        "middle_3", "ring_3", "pinky_3"}) {
    EXPECT_GE(model_.FindNode(n), 0) << n;
  }
}

TEST_F(ForwardKinematicsTest, RestPoseFingertipsStandStraightUp) {
  Pose(Phase{});
  const float wrist = kForearm;
  // Index: MCP at 0.447 HL distal and 0.251 HB radial; phalanges
  // 0.245 + 0.143 + 0.097 HL.
  ExpectNear(Tip("index_3"), {21.3f, wrist + 0.447f * kHl + 0.485f * kHl, 0});
  ExpectNear(Tip("middle_3"), {0, wrist + 0.446f * kHl + 0.544f * kHl, 0});
  ExpectNear(Tip("ring_3"), {-17.5f, wrist + 0.409f * kHl + 0.516f * kHl, 0});
  ExpectNear(Tip("pinky_3"), {-34.2f, wrist + 0.368f * kHl + 0.414f * kHl, 0});
  // Every finger segment points up with the palm facing +z.
  for (const char* n : {"index_1", "middle_2", "ring_3", "pinky_1", "palm"}) {
    EXPECT_NEAR(Node(n).y.y, 1, 1e-6) << n;
    EXPECT_NEAR(Node(n).z.z, 1, 1e-6) << n;
  }
}

TEST_F(ForwardKinematicsTest, RestThumbLiesBesideTheIndex) {
  Pose(Phase{});
  const Vec3 tip = Tip("thumb_3");
  EXPECT_GT(tip.x, 0.030f);  // Radial of the index MCP.
  EXPECT_LT(tip.x, 0.085f);
  EXPECT_GT(tip.y, (kForearm + 60) / 1000);                 // Up beside the palm,
  EXPECT_LT(tip.y, (kForearm + 0.447f * kHl + 45) / 1000);  // not past it.
}

// At its adduction limit the thumb lies against the side of the index,
// its IP joint still on the palm's side of the palm's mid-plane (the
// index's axis): at -15 2.8 mm palmar (its tip 1.2 mm dorsal, sunk into
// the index's side). The Sancho model's -30 took the IP joint 17.9 mm and
// the tip 29.2 mm to the back of the hand, through the index's base; -20
// already 4.2 mm.
TEST_F(ForwardKinematicsTest, AtItsAdductionLimitTheThumbStaysOnThePalmsSideOfTheIndex) {
  Phase p;
  p[Dof::kThumb1z] = GetDofInfo(static_cast<int>(Dof::kThumb1z)).min;
  Pose(p);
  const float limit_z = Inverse(Node("palm")).Apply(Node("thumb_3").t).z;
  EXPECT_GT(limit_z, 0.001f);
  // And it still adducts: the IP joint comes nearer the palm's mid-plane
  // than at rest (24.3 mm palmar).
  Pose(Phase{});
  EXPECT_LT(limit_z, Inverse(Node("palm")).Apply(Node("thumb_3").t).z - 0.010f);
}

TEST_F(ForwardKinematicsTest, NinetyDegreeMcpFlexionPointsTheFingerAtTheViewer) {
  Phase p;
  p[Dof::kIndex1x] = 90;
  Pose(p);
  const float mcp_y = kForearm + 0.447f * kHl;
  ExpectNear(Node("index_1").t, {21.3f, mcp_y, 0});
  // The straight finger now points along +z, toward the palm side.
  ExpectNear(Tip("index_3"), {21.3f, mcp_y, 0.485f * kHl});
  // Other fingers do not move.
  ExpectNear(Tip("middle_3"), {0, kForearm + 0.99f * kHl, 0});
}

TEST_F(ForwardKinematicsTest, PipFlexionDrivesTheDipByTheFactor) {
  Phase p;
  p[Dof::kMiddle2x] = 60;
  Pose(p);
  const Transform& middle = Node("middle_2");
  const Transform& distal = Node("middle_3");
  const float pip = std::acos(middle.y.y) * 180 / float(M_PI);
  const float total = std::acos(distal.y.y) * 180 / float(M_PI);
  EXPECT_NEAR(pip, 60, 1e-3);
  EXPECT_NEAR(total - pip, 60 * model_.dip_factor(), 1e-2);
  EXPECT_NEAR(model_.dip_factor(), 2.f / 3, 1e-3);
}

TEST_F(ForwardKinematicsTest, AbductionIsPositiveTowardTheThumb) {
  Phase p;
  p[Dof::kIndex1z] = 30;
  p[Dof::kPinky1z] = -30;
  Pose(p);
  const float len = 0.485f * kHl;
  ExpectNear(Tip("index_3"), {21.3f + len * 0.5f, kForearm + 0.447f * kHl + len * 0.8660254f, 0});
  EXPECT_LT(Tip("pinky_3").x, -0.0342f - 0.030f);  // Spread away from the thumb.
}

TEST_F(ForwardKinematicsTest, WristFlexionBendsThePalmForward) {
  Phase p;
  p[Dof::kWristX] = 90;
  Pose(p);
  ExpectNear(Node("middle_1").t, {0, kForearm, 0.446f * kHl});
  ExpectNear(Node("forearm").t, {0, 0, 0});
}

TEST_F(ForwardKinematicsTest, WristDeviationIsPositiveTowardTheThumb) {
  Phase p;
  p[Dof::kWristZ] = 20;
  Pose(p);
  EXPECT_GT(Node("middle_1").t.x, 0.02f);
}

TEST_F(ForwardKinematicsTest, HandTranslationIsInCentimetres) {
  Phase p;
  p[Dof::kHandTx] = 5;
  p[Dof::kHandTy] = -2;
  Pose(p);
  ExpectNear(Tip("middle_3"), {50, kForearm + 0.99f * kHl - 20, 0});
}

TEST_F(ForwardKinematicsTest, ForearmRotationTurnsThePalmTowardTheThumbSide) {
  Phase p;
  p[Dof::kHandY] = 90;
  Pose(p);
  // The palm's normal (+z) now faces +x; the index knuckle moves to -z.
  EXPECT_NEAR(Node("palm").z.x, 1, 1e-5);
  ExpectNear(Node("index_1").t, {0, kForearm + 0.447f * kHl, -21.3f});
}

TEST_F(ForwardKinematicsTest, AgreesWithTheNaiveImplementationOnRandomPoses) {
  std::mt19937 rng(7);
  std::vector<glm::mat4> naive;
  for (int trial = 0; trial < 2000; ++trial) {
    Phase p;
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      p[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
    }
    Pose(p);
    testing::NaiveForwardKinematics(model_, p, &naive);
    for (int i = 0; i < model_.node_count(); ++i) {
      ASSERT_LT(testing::MaxDifference(out_[i], naive[i]), 1e-5f)
          << "node " << model_.nodes()[i].name << " trial " << trial;
    }
  }
}

TEST_F(ForwardKinematicsTest, PortableKernelAgreesWithTheNaiveImplementation) {
  std::mt19937 rng(9);
  std::vector<glm::mat4> naive;
  std::vector<Transform> portable(model_.node_count());
  for (int trial = 0; trial < 500; ++trial) {
    Phase p;
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      p[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
    }
    ForwardKinematicsJob job;
    job.model = &model_;
    job.phase = &p;
    job.output = portable.data();
    job.output_size = model_.node_count();
    job.portable = true;
    ASSERT_TRUE(job.Run());
    testing::NaiveForwardKinematics(model_, p, &naive);
    for (int i = 0; i < model_.node_count(); ++i) {
      ASSERT_LT(testing::MaxDifference(portable[i], naive[i]), 1e-5f);
    }
  }
}

TEST_F(ForwardKinematicsTest, WritesNothingPastTheModelsNodes) {
  // The kernel stores columns 16 bytes at a time; the last node must not
  // spill into the caller's next element.
  std::vector<Transform> big(model_.node_count() + 1);
  big.back().x = {7, 7, 7};
  for (bool portable : {false, true}) {
    Phase p;
    p[Dof::kPinky1x] = 45;
    ForwardKinematicsJob job;
    job.model = &model_;
    job.phase = &p;
    job.output = big.data();
    job.output_size = static_cast<int>(big.size());
    job.portable = portable;
    ASSERT_TRUE(job.Run());
    EXPECT_EQ(big.back().x.x, 7);
    EXPECT_EQ(big.back().x.y, 7);
  }
}

TEST_F(ForwardKinematicsTest, AgreesWithTheNaiveImplementationFarOutsideLimits) {
  // The fast sine/cosine must hold for any angle, not just anatomical ones.
  std::vector<glm::mat4> naive;
  for (float angle : {-720.f, -359.f, -181.f, 181.f, 270.f, 1000.f}) {
    Phase p;
    for (int d = 2; d < kDofCount; ++d) p[d] = angle + d;
    Pose(p);
    testing::NaiveForwardKinematics(model_, p, &naive);
    for (int i = 0; i < model_.node_count(); ++i) {
      ASSERT_LT(testing::MaxDifference(out_[i], naive[i]), 1e-5f) << angle;
    }
  }
}

TEST_F(ForwardKinematicsTest, JobRejectsMissingInputsAndShortOutput) {
  Phase p;
  ForwardKinematicsJob job;
  EXPECT_FALSE(job.Validate());
  job.model = &model_;
  job.phase = &p;
  job.output = out_.data();
  job.output_size = model_.node_count() - 1;
  EXPECT_FALSE(job.Run());
  job.output_size = model_.node_count();
  EXPECT_TRUE(job.Run());
}

}  // namespace
}  // namespace dactyl
