// SPDX-License-Identifier: MIT
#include "dactyl/collision.h"

#include <gtest/gtest.h>

#include "dactyl/alphabet_collisions.h"
#include "dactyl/forward_kinematics.h"
#include "dactyl/speller.h"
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

TEST_F(CollisionTest, EverySegmentHasACapsuleAndThePalmFour) {
  const CollisionModel c(model_);
  EXPECT_EQ(c.capsules().size(), 16u + 4u);  // 15 digit segments, forearm, palm.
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
  EXPECT_TRUE(SweepTimeline(collisions, model_, t, 0, t.Duration(), kDefaultCollisionTolerance).empty());
  // A fast crossing: far apart at both ends, through each other between.
  Phase a_side, b_side;
  a_side[Dof::kIndex1z] = 28;
  a_side[Dof::kMiddle1z] = -14;
  b_side = a_side;
  a.letters[0].gesture.phases = {a_side, a_side};
  b_side[Dof::kIndex1z] = -20;
  b_side[Dof::kMiddle1z] = 14;
  b_side[Dof::kIndex1x] = 0;
  a.letters[1].gesture.phases = {b_side, b_side};
  a.timing.rotation_speed = 5000;  // Too fast for a fixed 60 Hz sampling.
  a.timing.min_transition = 0.001f;
  const Timeline fast = SpellLetters({0, 1}, a, direct).timeline;
  const std::vector<SweptContact> hits =
      SweepTimeline(collisions, model_, fast, fast.letters[0].hold_end,
                    fast.letters[1].hold_start, kDefaultCollisionTolerance);
  ASSERT_FALSE(hits.empty());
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
  EXPECT_NE(p[0].ToString().find("fx/A.xml: warning: hold phase: parts pass through each other: index_"),
            std::string::npos) << p.ToString();
}

}  // namespace
}  // namespace dactyl
