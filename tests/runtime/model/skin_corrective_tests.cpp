// SPDX-License-Identifier: MIT
// Corrective shapes (dactyl/model/skin.h): how much of each a pose takes,
// how SkinVertices adds them, and what ValidateSkin refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"
#include "test_util.h"

namespace dactyl {
namespace {

constexpr float kPi = 3.14159265f;

class SkinCorrectiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    rest_ = Fk(Phase{});
    // One vertex a node, bound wholly to it at its origin, pointing +z.
    for (int i = 0; i < model_.node_count(); ++i) {
      const HandNode& node = model_.nodes()[i];
      skin_.joints.push_back({node.name, node.parent, rest_[i], i, Transform{}});
      skin_.mesh.positions.push_back(rest_[i].t);
      skin_.mesh.normals.push_back({0, 0, 1});
      skin_.joint_indices.push_back({static_cast<uint8_t>(i), 0, 0, 0});
      skin_.weights.push_back({1, 0, 0, 0});
    }
    skin_.mesh.indices = {0, 1, 2};
    palm_ = model_.FindNode("palm");
    thumb_ = model_.FindNode("thumb_1");
  }
  std::vector<Transform> Fk(const Phase& phase) const {
    std::vector<Transform> out(model_.node_count());
    ComputeForwardKinematics(model_, phase, out.data(), model_.node_count());
    return out;
  }
  // A shape on `node`, from `from` to `to` degrees, moving the node's own
  // vertex by `offset` (and its normal toward +y).
  SkinCorrective Shape(int node, float from, float to, Vec3 offset) const {
    SkinCorrective c;
    c.name = model_.nodes()[node].name + " shape";
    c.node = node;
    c.parent = model_.nodes()[node].parent;
    c.from = from * kPi / 180;
    c.to = to * kPi / 180;
    c.offsets.assign(skin_.vertex_count(), Vec3{});
    c.normal_offsets.assign(skin_.vertex_count(), Vec3{});
    c.offsets[node] = offset;
    c.normal_offsets[node] = {0, 2, -1};
    return c;
  }
  float Amount(const Skin& skin, const Phase& phase, int shape = 0) const {
    float amounts[kMaxSkinCorrectives] = {};
    const std::vector<Transform> pose = Fk(phase);
    CorrectiveAmounts(skin, rest_.data(), pose.data(), amounts);
    return amounts[shape];
  }
  HandModel model_;
  std::vector<Transform> rest_;
  Skin skin_;
  int palm_ = -1, thumb_ = -1;
};

TEST_F(SkinCorrectiveTest, TheAmountFollowsTheFlexionItIsDrivenBy) {
  Skin skin = skin_;
  skin.correctives = {Shape(palm_, 0, 80, {0, 0, 0.01f}), Shape(palm_, 0, -70, {0, 0, -0.01f}),
                      Shape(thumb_, 20, 60, {0.01f, 0, 0})};
  std::string why;
  ASSERT_TRUE(ValidateSkin(skin, model_, &why)) << why;
  EXPECT_NEAR(Amount(skin, Phase{}, 0), 0, 1e-6);
  Phase p;
  p[Dof::kWristX] = 40;
  EXPECT_NEAR(Amount(skin, p, 0), 0.5f, 1e-4);
  EXPECT_NEAR(Amount(skin, p, 1), 0, 1e-6);  // The other way: none.
  // The wrist's deviation and the forearm's rotation do not drive it.
  p[Dof::kWristZ] = -30;
  p[Dof::kHandY] = 70;
  EXPECT_NEAR(Amount(skin, p, 0), 0.5f, 1e-4);
  p[Dof::kWristX] = 80;
  EXPECT_NEAR(Amount(skin, p, 0), 1, 1e-4);
  p[Dof::kWristX] = -35;
  EXPECT_NEAR(Amount(skin, p, 0), 0, 1e-6);
  EXPECT_NEAR(Amount(skin, p, 1), 0.5f, 1e-4);
  // The thumb's from 20 degrees of CMC flexion, whatever its other DOFs.
  for (float y : {-30.f, 0.f, 60.f}) {
    for (float z : {-15.f, 0.f, 70.f}) {
      Phase t;
      t[Dof::kThumb1y] = y;
      t[Dof::kThumb1z] = z;
      t[Dof::kThumb1x] = 10;
      EXPECT_NEAR(Amount(skin, t, 2), 0, 1e-6) << y << " " << z;
      t[Dof::kThumb1x] = 40;
      EXPECT_NEAR(Amount(skin, t, 2), 0.5f, 1e-3) << y << " " << z;
      t[Dof::kThumb1x] = 60;
      EXPECT_NEAR(Amount(skin, t, 2), 1, 1e-3) << y << " " << z;
    }
  }
}

TEST_F(SkinCorrectiveTest, SkinVerticesAddsTheShapesByTheirAmountsBeforeSkinning) {
  Skin skin = skin_;
  skin.correctives = {Shape(palm_, 0, 80, {0, 0, 0.01f})};
  Phase p;
  p[Dof::kWristX] = 40;
  const std::vector<Transform> pose = Fk(p);
  std::vector<Vec3> plain, corrected, normals;
  std::vector<Transform> transforms(skin.joint_count());
  PoseSkinJoints(skin, rest_.data(), pose.data(), transforms.data());
  SkinVertices(skin, transforms.data(), nullptr, &plain, nullptr);
  SkinVerticesAt(skin, rest_.data(), pose.data(), &corrected, &normals);
  // Half of 10 mm along the palm's own z, turned with it.
  const Vec3 expected = plain[palm_] + pose[palm_].Rotate({0, 0, 0.005f});
  EXPECT_NEAR(corrected[palm_].x, expected.x, 1e-6);
  EXPECT_NEAR(corrected[palm_].y, expected.y, 1e-6);
  EXPECT_NEAR(corrected[palm_].z, expected.z, 1e-6);
  // Its normal: (0, 0, 1) + 0.5 (0, 2, -1), normalised, turned with it.
  const Vec3 n = pose[palm_].Rotate(Vec3{0, 1, 0.5f} * (1 / std::sqrt(1.25f)));
  EXPECT_NEAR(normals[palm_].x, n.x, 1e-5);
  EXPECT_NEAR(normals[palm_].y, n.y, 1e-5);
  EXPECT_NEAR(normals[palm_].z, n.z, 1e-5);
  // The others do not move.
  for (int v = 0; v < skin.vertex_count(); ++v) {
    if (v == palm_) continue;
    EXPECT_EQ(corrected[v].x, plain[v].x) << v;
    EXPECT_EQ(corrected[v].z, plain[v].z) << v;
  }
  // At rest, none.
  SkinVerticesAt(skin, rest_.data(), rest_.data(), &corrected, nullptr);
  EXPECT_EQ(corrected[palm_].z, skin.mesh.positions[palm_].z);
}

TEST_F(SkinCorrectiveTest, ValidateSkinRefusesBadShapes) {
  struct Case {
    const char* what;
    void (*spoil)(SkinCorrective*);
    const char* why;
  };
  const Case cases[] = {
      {"short offsets", [](SkinCorrective* c) { c->offsets.pop_back(); }, "not one offset"},
      {"short normal offsets", [](SkinCorrective* c) { c->normal_offsets.clear(); },
       "not one offset"},
      {"the root", [](SkinCorrective* c) { c->node = 0, c->parent = -1; }, "driven by no joint"},
      {"a wrong parent", [](SkinCorrective* c) { c->parent = c->node; }, "driven by no joint"},
      {"no node", [](SkinCorrective* c) { c->node = 99; }, "driven by no joint"},
      {"no axis",
       [](SkinCorrective* c) {
         c->axis = {0, 0, 0};
       },
       "no unit axis"},
      {"no range", [](SkinCorrective* c) { c->to = c->from; }, "no range"},
      {"a NaN range", [](SkinCorrective* c) { c->to = std::numeric_limits<float>::quiet_NaN(); },
       "no range"},
      {"an infinite offset",
       [](SkinCorrective* c) { c->offsets[3].y = std::numeric_limits<float>::infinity(); },
       "not finite"},
  };
  for (const Case& k : cases) {
    Skin skin = skin_;
    skin.correctives = {Shape(palm_, 0, 80, {0, 0, 0.01f})};
    k.spoil(&skin.correctives[0]);
    std::string why;
    EXPECT_FALSE(ValidateSkin(skin, model_, &why)) << k.what;
    EXPECT_NE(why.find(k.why), std::string::npos) << k.what << ": " << why;
    EXPECT_NE(why.find("palm shape"), std::string::npos) << k.what << ": " << why;
  }
  Skin five = skin_;
  five.correctives.assign(kMaxSkinCorrectives + 1, Shape(palm_, 0, 80, {0, 0, 0.01f}));
  std::string why;
  EXPECT_FALSE(ValidateSkin(five, model_, &why));
  EXPECT_NE(why.find("at most 4 corrective shapes"), std::string::npos) << why;
}

}  // namespace
}  // namespace dactyl
