// SPDX-License-Identifier: MIT
#include "dactyl/app/framing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "dactyl/model/forward_kinematics.h"
#include "test_util.h"

namespace dactyl::app {
namespace {

class FramingTest : public testing::HandAndFixtureTest {};

const Phase& Hold(const Alphabet& a, const char* name) {
  return a.letters[a.FindLetter(name)].gesture.Hold();
}

// The box is every joint and every segment's tip but the forearm's, and
// nothing else.
TEST_F(FramingTest, TheExtentIsTheJointsAndTipsWithoutTheForearm) {
  for (const char* name : {"A", "B", "L", "J"}) {
    const Phase& pose = Hold(fixture_, name);
    std::vector<Transform> nodes(model_.node_count());
    ASSERT_TRUE(ComputeForwardKinematics(model_, pose, nodes.data(), model_.node_count()));
    const HandExtent box = MeasureHand(model_, pose);
    ASSERT_FALSE(box.empty);
    bool touches_lo_x = false, touches_hi_y = false;
    for (int i = 1; i < model_.node_count(); ++i) {
      const Vec3 tip = nodes[i].Apply({0, model_.nodes()[i].length, 0});
      for (const Vec3& p : {nodes[i].t, tip}) {
        EXPECT_GE(p.x, box.lo.x);
        EXPECT_LE(p.y, box.hi.y);
        EXPECT_GE(p.z, box.lo.z);
        touches_lo_x = touches_lo_x || p.x == box.lo.x;
        touches_hi_y = touches_hi_y || p.y == box.hi.y;
      }
    }
    EXPECT_TRUE(touches_lo_x && touches_hi_y) << name << ": the box is not the tightest";
    // The forearm's joint (the elbow end) lies well below the hand.
    EXPECT_LT(nodes[0].t.y, box.lo.y) << name;
  }
}

TEST_F(FramingTest, ALeftHandIsFramedMirrored) {
  const Phase& pose = Hold(fixture_, "L");
  gl::Camera right, left;
  right.set_yaw(30);
  left.set_yaw(30);
  FrameHand(model_, pose, false, &right);
  FrameHand(model_, pose, true, &left);
  const Vec3 c = MeasureHand(model_, pose).Centre();
  EXPECT_FLOAT_EQ(right.target().x, c.x);
  EXPECT_FLOAT_EQ(left.target().x, -c.x);
  EXPECT_FLOAT_EQ(left.target().y, right.target().y);
  EXPECT_FLOAT_EQ(left.target().z, right.target().z);
  EXPECT_EQ(left.yaw(), 30);  // Angle and distance kept.
  EXPECT_EQ(left.distance(), gl::Camera().distance());
}

}  // namespace
}  // namespace dactyl::app
