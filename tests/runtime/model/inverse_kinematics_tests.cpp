// SPDX-License-Identifier: MIT
// Posing by dragging: a fingertip dragged to a reachable target gets there
// within 1 mm, moving only its finger; to one out of reach it stops at the
// pose nearest it, at a limit, and stays there however often it is asked.
#include "dactyl/model/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "test_util.h"

namespace dactyl {
namespace {

class IkTest : public ::testing::Test {
 protected:
  void SetUp() override { model_ = testing::LoadBundledHand(); }
  Vec3 Tip(const Phase& pose, int node) {
    std::vector<Transform> nodes(model_.node_count());
    ComputeForwardKinematics(model_, pose, nodes.data(), model_.node_count());
    return nodes[node].Apply({0, model_.nodes()[node].length, 0});
  }
  float Distance(Vec3 a, Vec3 b) { return std::sqrt(Dot(a - b, a - b)); }
  HandModel model_;
};

TEST_F(IkTest, EachNodeMovesItsOwnChain) {
  const std::vector<int> index = IkDofs(model_, model_.FindNode("index_3"), false);
  EXPECT_EQ(index,
            (std::vector<int>{static_cast<int>(Dof::kIndex1z), static_cast<int>(Dof::kIndex1x),
                              static_cast<int>(Dof::kIndex2x)}));
  const std::vector<int> thumb = IkDofs(model_, model_.FindNode("thumb_3"), false);
  EXPECT_EQ(thumb.size(), 4u);
  const std::vector<int> palm = IkDofs(model_, model_.FindNode("palm"), false);
  EXPECT_EQ(palm,
            (std::vector<int>{static_cast<int>(Dof::kWristZ), static_cast<int>(Dof::kWristX)}));
  const std::vector<int> with_wrist = IkDofs(model_, model_.FindNode("index_2"), true);
  EXPECT_EQ(with_wrist.size(), 5u);  // The wrist's two, and index_1z, _1x, _2x.
  EXPECT_TRUE(IkDofs(model_, model_.FindNode("forearm"), true).empty());
}

// Targets that a pose inside the limits reaches (the tip of random finger
// poses): dragged there from the rest pose in steps, as a mouse drags.
TEST_F(IkTest, AReachableTargetIsReachedWithinAMillimetre) {
  const int node = model_.FindNode("index_3");
  const std::vector<int> dofs = IkDofs(model_, node, false);
  for (const auto& [mcp, pip, spread] : {std::tuple{40.f, 30.f, 5.f},
                                         {80.f, 90.f, -10.f},
                                         {-20.f, 10.f, 20.f},
                                         {95.f, 100.f, 0.f}}) {
    Phase goal_pose;
    goal_pose[Dof::kIndex1x] = mcp;
    goal_pose[Dof::kIndex2x] = pip;
    goal_pose[Dof::kIndex1z] = spread;
    const Vec3 target = Tip(goal_pose, node);
    Phase pose;
    pose[Dof::kMiddle1x] = 33;  // Another finger: must stay.
    const Vec3 start = Tip(pose, node);
    float left = 1;
    for (int step = 1; step <= 10; ++step) {  // Ten mouse moves.
      const Vec3 on_the_way = start + (target - start) * (step / 10.f);
      left = SolveIk(model_, {node, {0, model_.nodes()[node].length, 0}, on_the_way}, dofs, &pose);
    }
    for (int k = 0; k < 5 && left > 0.001f; ++k) {  // The mouse rests.
      left = SolveIk(model_, {node, {0, model_.nodes()[node].length, 0}, target}, dofs, &pose);
    }
    EXPECT_LT(left, 0.001f) << mcp << " " << pip;
    EXPECT_LT(Distance(Tip(pose, node), target), 0.001f);
    EXPECT_EQ(pose[Dof::kMiddle1x], 33);
    EXPECT_TRUE(IsWithinLimits(pose));
  }
}

TEST_F(IkTest, AnUnreachableTargetStopsAtALimitWithoutJitter) {
  const int node = model_.FindNode("index_3");
  const std::vector<int> dofs = IkDofs(model_, node, false);
  const IkGoal far{node, {0, model_.nodes()[node].length, 0}, {0.5f, 0.9f, -0.4f}};
  Phase pose;
  float left = 0;
  for (int k = 0; k < 30; ++k) left = SolveIk(model_, far, dofs, &pose);
  EXPECT_GT(left, 0.3f);
  const Phase settled = pose;
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR(SolveIk(model_, far, dofs, &pose), left, 1e-6);
    EXPECT_EQ(pose, settled);  // Not a hair's movement.
  }
  bool at_limit = false;
  for (int d : dofs) {
    const DofInfo& info = GetDofInfo(d);
    at_limit |= pose[d] == info.min || pose[d] == info.max;
  }
  EXPECT_TRUE(at_limit);
  EXPECT_TRUE(IsWithinLimits(pose));
}

}  // namespace
}  // namespace dactyl
