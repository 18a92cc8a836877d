// SPDX-License-Identifier: MIT
#include "dactyl/io/hand_model_io.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace dactyl {
namespace {

TEST(HandModelIoTest, BundledModelDrivesEveryDofAndLoadsCleanly) {
  const Result<HandModel> r = LoadHandModel(testing::SourcePath("assets/hand/hand.json"));
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_TRUE(r.problems.empty()) << r.problems.ToString();
  const HandModel& m = *r.value;
  bool driven[kDofCount] = {};
  for (const Channel& c : m.channels()) driven[c.dof] = true;
  for (int d = 0; d < kDofCount; ++d) EXPECT_TRUE(driven[d]) << d;
  // Parents come before children.
  for (int i = 1; i < m.node_count(); ++i) {
    EXPECT_GE(m.nodes()[i].parent, 0);
    EXPECT_LT(m.nodes()[i].parent, i);
  }
}

TEST(HandModelIoTest, SegmentLengthsAreTheAnthropometricRatios) {
  const HandModel m = testing::LoadBundledHand();
  const float hl = 0.189f;
  const struct {
    const char* node;
    float ratio;
  } kRatios[] = {{"index_1", 0.245f},  {"index_2", 0.143f},  {"index_3", 0.097f},
                 {"middle_1", 0.266f}, {"middle_2", 0.170f}, {"middle_3", 0.108f},
                 {"ring_1", 0.244f},   {"ring_2", 0.165f},   {"ring_3", 0.107f},
                 {"pinky_1", 0.204f},  {"pinky_2", 0.117f},  {"pinky_3", 0.093f},
                 {"thumb_1", 0.251f},  {"thumb_2", 0.196f},  {"thumb_3", 0.158f}};
  for (const auto& r : kRatios) {
    const int i = m.FindNode(r.node);
    ASSERT_GE(i, 0) << r.node;
    EXPECT_NEAR(m.nodes()[i].length, r.ratio * hl, 0.0001f) << r.node;
    // The child joint sits at the end of the segment.
    for (const HandNode& child : m.nodes()) {
      if (child.parent == i) {
        EXPECT_NEAR(child.offset.y, m.nodes()[i].length, 1e-6) << child.name;
      }
    }
    EXPECT_GT(m.nodes()[i].radius, 0.005f) << r.node;
  }
}

TEST(HandModelIoTest, DipChannelsCarryTheFactor) {
  const HandModel m = testing::LoadBundledHand();
  const HandNode& distal = m.nodes()[m.FindNode("index_3")];
  ASSERT_EQ(distal.channels.size(), 1u);
  EXPECT_EQ(distal.channels[0].dof, static_cast<int>(Dof::kIndex2x));
  EXPECT_NEAR(distal.channels[0].scale, m.dip_factor(), 1e-6);
}

TEST(HandModelIoTest, UnusedDofIsAWarning) {
  const std::string json = R"({"format": "dactyl-hand-model", "version": 1,
    "units": "mm", "nodes": [{"name": "root",
    "channels": [{"dof": "hand_tx", "translate": "x"}]}]})";
  const Result<HandModel> r = ParseHandModel(json, "tiny.json");
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  EXPECT_EQ(r.problems.WarningCount(), kDofCount - 1);
  EXPECT_EQ(r.problems[0].ToString(), "tiny.json: warning: DOF hand_ty drives no channel");
}

// A node rejected early (here for its offset) still owns its channels'
// lines: the next node's channel error names its own line. And the node
// after a rejected first node is not taken for the root.
TEST(HandModelIoTest, ErrorsAfterARejectedNodeNameTheirOwnLines) {
  const std::string json = R"({"format": "dactyl-hand-model", "version": 1,
    "units": "mm", "nodes": [
    {"name": "forearm", "channels": [{"dof": "hand_tx", "translate": "x"}]},
    {"name": "palm", "parent": "forearm", "offset": [0, 240],
     "channels": [{"dof": "wrist_x", "rotate": "x"}]},
    {"name": "index_1", "parent": "forearm",
     "channels": [{"dof": "index_1q", "rotate": "x"}]}]})";
  const Result<HandModel> r = ParseHandModel(json, "hand.json");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.problems.ErrorCount(), 2) << r.problems.ToString();
  EXPECT_EQ(r.problems[1].ToString(), "hand.json:7: error: node 'index_1': unknown DOF 'index_1q'");

  const std::string no_root = R"({"format": "dactyl-hand-model", "version": 1,
    "units": "mm", "nodes": [
    {"name": "forearm", "offset": "far"},
    {"name": "palm", "channels": [{"dof": "hand_ty", "translate": "y"}]}]})";
  const Result<HandModel> s = ParseHandModel(no_root, "hand.json");
  ASSERT_EQ(s.problems.ErrorCount(), 2) << s.problems.ToString();
  EXPECT_EQ(s.problems[1].ToString(),
            "hand.json:4: error: node 'palm': only the first node may have no parent");
}

}  // namespace
}  // namespace dactyl
