// SPDX-License-Identifier: MIT
// BuildBvh: the hierarchy's names, offsets and channels, the frames, and a
// round trip: the file read back by a small BVH reader below and composed
// down its hierarchy gives our FK.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "dactyl/export/bvh_export.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

// A BVH file read the way the format says, knowing nothing of Dactyl:
// joints in the order they appear, each with its OFFSET, its channel names
// in order, and its End Site's OFFSET when it has one.
struct ReadJoint {
  std::string name;
  int parent = -1;
  double offset[3] = {0, 0, 0};
  std::vector<std::string> channels;
  bool has_end = false;
  double end[3] = {0, 0, 0};
};
struct ReadBvh {
  std::vector<ReadJoint> joints;
  int frames = -1;
  double frame_time = 0;
  std::vector<std::vector<double>> motion;  // One row a frame.
  int end_sites = 0;
};

ReadBvh Parse(const std::string& text) {
  ReadBvh bvh;
  std::istringstream in(text);
  std::string word;
  std::vector<int> open;  // The joints whose braces are open.
  bool in_end = false;
  in >> word;
  EXPECT_EQ(word, "HIERARCHY");
  while (in >> word && word != "MOTION") {
    if (word == "ROOT" || word == "JOINT") {
      ReadJoint j;
      in >> j.name;
      j.parent = open.empty() ? -1 : open.back();
      EXPECT_EQ(word == "ROOT", open.empty()) << j.name;
      bvh.joints.push_back(j);
      open.push_back(static_cast<int>(bvh.joints.size()) - 1);
      in >> word;
      EXPECT_EQ(word, "{");
    } else if (word == "End") {
      in >> word;
      EXPECT_EQ(word, "Site");
      in >> word;
      EXPECT_EQ(word, "{");
      in_end = true;
      bvh.joints[open.back()].has_end = true;
      ++bvh.end_sites;
    } else if (word == "OFFSET") {
      double* o = in_end ? bvh.joints[open.back()].end : bvh.joints[open.back()].offset;
      in >> o[0] >> o[1] >> o[2];
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int k = 0; k < n; ++k) {
        in >> word;
        bvh.joints[open.back()].channels.push_back(word);
      }
    } else if (word == "}") {
      if (in_end) {
        in_end = false;
      } else {
        open.pop_back();
      }
    } else {
      ADD_FAILURE() << "unexpected '" << word << "' in the hierarchy";
      return bvh;
    }
  }
  EXPECT_TRUE(open.empty());
  in >> word;
  EXPECT_EQ(word, "Frames:");
  in >> bvh.frames >> word;
  EXPECT_EQ(word, "Frame");
  in >> word;
  EXPECT_EQ(word, "Time:");
  in >> bvh.frame_time;
  size_t channels = 0;
  for (const ReadJoint& j : bvh.joints) channels += j.channels.size();
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> values;
    double v;
    while (row >> v) values.push_back(v);
    EXPECT_EQ(values.size(), channels) << "frame " << bvh.motion.size();
    bvh.motion.push_back(values);
  }
  return bvh;
}

// A rigid transform in double: rotation r[row][col], translation t.
struct Pose {
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double t[3] = {0, 0, 0};
  Pose Then(const Pose& b) const {  // this * b.
    Pose out;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        out.r[i][j] = r[i][0] * b.r[0][j] + r[i][1] * b.r[1][j] + r[i][2] * b.r[2][j];
      }
      out.t[i] = r[i][0] * b.t[0] + r[i][1] * b.t[1] + r[i][2] * b.t[2] + t[i];
    }
    return out;
  }
  Vec3 Apply(const double p[3]) const {
    double o[3];
    for (int i = 0; i < 3; ++i) o[i] = r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2] + t[i];
    return {static_cast<float>(o[0]), static_cast<float>(o[1]), static_cast<float>(o[2])};
  }
};

Pose Rotation(int axis, double degrees) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  Pose p;
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  p.r[i][i] = c;
  p.r[i][j] = -s;
  p.r[j][i] = s;
  p.r[j][j] = c;
  return p;
}

// Every joint's placement at frame `f`, in metres, by the usual reading:
// placement = parent * T(position channels, or OFFSET) * the rotation
// channels in their listed order.
std::vector<Pose> Compose(const ReadBvh& bvh, int f) {
  std::vector<Pose> world(bvh.joints.size());
  size_t c = 0;
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    const ReadJoint& joint = bvh.joints[j];
    Pose local;
    for (int k = 0; k < 3; ++k) local.t[k] = joint.offset[k];
    Pose rotation;
    for (const std::string& name : joint.channels) {
      const double v = bvh.motion[f][c++];
      const int axis = name[0] - 'X';
      if (name.find("position") != std::string::npos) {
        local.t[axis] = v;
      } else {
        rotation = rotation.Then(Rotation(axis, v));
      }
    }
    for (double& t : local.t) t /= 100;  // Centimetres.
    local = local.Then(rotation);
    world[j] = joint.parent < 0 ? local : world[joint.parent].Then(local);
  }
  return world;
}

const char* const kNames[] = {"elbow",  "wrist",  "thumb1",  "thumb2",  "thumb3",  "index1",
                              "index2", "index3", "middle1", "middle2", "middle3", "ring1",
                              "ring2",  "ring3",  "pinky1",  "pinky2",  "pinky3"};

class BvhExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    alphabet_ = *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
  }
  BvhMotion Export(const std::string& text, BvhOptions options = {}) {
    timeline_ = Spell(text, alphabet_).timeline;
    return BuildBvh(model_, timeline_, options);
  }
  // Our FK at time t, mirrored for a left hand.
  std::vector<Transform> Fk(float t, bool left) const {
    Phase pose;
    SampleTimeline(timeline_, t, &pose);
    std::vector<Transform> now(model_.node_count());
    ComputeForwardKinematics(model_, pose, now.data(), model_.node_count());
    if (left) {
      for (Transform& p : now) p = MirroredX(p);
    }
    return now;
  }
  // Every joint and End Site of `bvh` at frame f against our FK, to 0.1 mm,
  // and each joint's turn (placement times its rest rotation) to 1e-5.
  void ExpectFk(const ReadBvh& bvh, int f, bool left) const {
    const std::vector<Transform> ours = Fk(static_cast<float>(f * bvh.frame_time), left);
    std::vector<Transform> rest(model_.node_count());
    ComputeForwardKinematics(model_, Phase{}, rest.data(), model_.node_count());
    const std::vector<Pose> theirs = Compose(bvh, f);
    ASSERT_EQ(theirs.size(), ours.size());
    for (size_t j = 0; j < ours.size(); ++j) {
      const HandNode& node = model_.nodes()[j];
      const std::string what = "frame " + std::to_string(f) + " " + bvh.joints[j].name;
      const double zero[3] = {0, 0, 0};
      const Vec3 p = theirs[j].Apply(zero);
      EXPECT_NEAR(p.x, ours[j].t.x, 1e-4) << what;
      EXPECT_NEAR(p.y, ours[j].t.y, 1e-4) << what;
      EXPECT_NEAR(p.z, ours[j].t.z, 1e-4) << what;
      if (bvh.joints[j].has_end) {
        const double end[3] = {bvh.joints[j].end[0] / 100, bvh.joints[j].end[1] / 100,
                               bvh.joints[j].end[2] / 100};
        const Vec3 tip = theirs[j].Apply(end);
        const Vec3 our_tip = ours[j].Apply({0, node.length, 0});
        EXPECT_NEAR(tip.x, our_tip.x, 1e-4) << what << " tip";
        EXPECT_NEAR(tip.y, our_tip.y, 1e-4) << what << " tip";
        EXPECT_NEAR(tip.z, our_tip.z, 1e-4) << what << " tip";
      }
      // The joint's frame: BVH turns the rest frame, so turn * rest = ours.
      const Transform r = left ? MirroredX(rest[j]) : rest[j];
      const Vec3 rest_axes[3] = {r.x, r.y, r.z};
      const Vec3 our_axes[3] = {ours[j].x, ours[j].y, ours[j].z};
      for (int a = 0; a < 3; ++a) {
        const double axis[3] = {rest_axes[a].x, rest_axes[a].y, rest_axes[a].z};
        const Vec3 turned = theirs[j].Apply(axis) - p;
        EXPECT_NEAR(turned.x, our_axes[a].x, 1e-5) << what << " axis " << a;
        EXPECT_NEAR(turned.y, our_axes[a].y, 1e-5) << what << " axis " << a;
        EXPECT_NEAR(turned.z, our_axes[a].z, 1e-5) << what << " axis " << a;
      }
    }
  }

  HandModel model_;
  Alphabet alphabet_;
  Timeline timeline_;
};

TEST_F(BvhExportTest, TheJointsAreNamedAfterHAnim) {
  const BvhMotion motion = Export("Hi");
  ASSERT_TRUE(motion.complete);
  const ReadBvh bvh = Parse(motion.text);
  ASSERT_EQ(bvh.joints.size(), 17u);
  EXPECT_EQ(motion.joints, 17);
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    EXPECT_EQ(bvh.joints[j].name, std::string("r_") + kNames[j]);
    // Listed as the model lists its nodes, under the same parents.
    EXPECT_EQ(bvh.joints[j].parent, model_.nodes()[j].parent) << bvh.joints[j].name;
  }
  EXPECT_EQ(bvh.joints[0].channels,
            (std::vector<std::string>{"Xposition", "Yposition", "Zposition", "Zrotation",
                                      "Yrotation", "Xrotation"}));
  for (size_t j = 1; j < bvh.joints.size(); ++j) {
    EXPECT_EQ(bvh.joints[j].channels,
              (std::vector<std::string>{"Zrotation", "Yrotation", "Xrotation"}));
  }
  // End Sites at the five fingertips, a distal segment's length away.
  EXPECT_EQ(bvh.end_sites, 5);
  const ReadJoint& index3 = bvh.joints[model_.FindNode("index_3")];
  ASSERT_TRUE(index3.has_end);
  EXPECT_NEAR(std::hypot(index3.end[0], index3.end[1], index3.end[2]),
              100 * model_.nodes()[model_.FindNode("index_3")].length, 1e-3);
  // Rest offsets in centimetres: the wrist 24 cm up the forearm.
  EXPECT_NEAR(bvh.joints[1].offset[1], 24, 1e-3);
}

TEST(BvhJointNameTest, MapsTheModelsNodes) {
  EXPECT_EQ(BvhJointName("palm", false), "r_wrist");
  EXPECT_EQ(BvhJointName("forearm", true), "l_elbow");
  EXPECT_EQ(BvhJointName("pinky_3", true), "l_pinky3");
  EXPECT_EQ(BvhJointName("thumb_1", false), "r_thumb1");
  EXPECT_EQ(BvhJointName("extra bone-2", false), "r_extra_bone_2");
}

TEST(BvhFrameCountTest, OneFrameEachSampleThroughTheEnd) {
  EXPECT_EQ(BvhFrameCount(1, 60), 61);
  EXPECT_EQ(BvhFrameCount(1.01f, 60), 62);  // 60.6 frames: the last past the end.
  EXPECT_EQ(BvhFrameCount(2, 25), 51);
  EXPECT_EQ(BvhFrameCount(0.5f + 1e-7f, 30), 16);  // Rounding is not a frame.
  EXPECT_EQ(BvhFrameCount(0, 60), 1);
}

TEST_F(BvhExportTest, HasAFrameASampleAtTheFps) {
  for (float fps : {24.f, 60.f}) {
    const BvhMotion motion = Export("Hello", {fps, false});
    const ReadBvh bvh = Parse(motion.text);
    const int expected = BvhFrameCount(timeline_.Duration(), fps);
    EXPECT_EQ(static_cast<int>(std::ceil(timeline_.Duration() * fps)) + 1, expected);
    EXPECT_EQ(bvh.frames, expected);
    EXPECT_EQ(motion.frames, expected);
    EXPECT_EQ(static_cast<int>(bvh.motion.size()), expected);
    EXPECT_NEAR(bvh.frame_time, 1.0 / fps, 1e-9);
    // The last frame is at or past the end, the one before it short of it.
    EXPECT_GE((expected - 1) * bvh.frame_time, timeline_.Duration() - 1e-4);
    EXPECT_LT((expected - 2) * bvh.frame_time, timeline_.Duration());
  }
}

TEST_F(BvhExportTest, ComposedDownItsHierarchyItIsOurFk) {
  // J and Z move the hand (the root's positions), doubled letters slide it,
  // the thumb turns from its rest rotation.
  const ReadBvh bvh = Parse(Export("JAZZ bot", {30, false}).text);
  ASSERT_GT(bvh.motion.size(), 20u);
  // The root moves and the forearm turns at some frame.
  bool moved = false;
  for (const std::vector<double>& row : bvh.motion) {
    moved = moved || std::fabs(row[0]) > 0.5 || std::fabs(row[1]) > 0.5;
  }
  EXPECT_TRUE(moved);
  for (size_t f = 0; f < bvh.motion.size(); f += 1) ExpectFk(bvh, static_cast<int>(f), false);
}

TEST_F(BvhExportTest, ALeftHandIsTheRightOneMirroredWithLeftNames) {
  const ReadBvh bvh = Parse(Export("Hello", {20, true}).text);
  ASSERT_EQ(bvh.joints.size(), 17u);
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    EXPECT_EQ(bvh.joints[j].name, std::string("l_") + kNames[j]);
  }
  EXPECT_LT(bvh.joints[model_.FindNode("thumb_1")].offset[0], 0) << "the thumb on the -x side";
  for (size_t f = 0; f < bvh.motion.size(); f += 3) ExpectFk(bvh, static_cast<int>(f), true);
}

TEST_F(BvhExportTest, AnglesDoNotJumpBetweenFrames) {
  const ReadBvh bvh = Parse(Export("JAZZ Quiz", {60, false}).text);
  for (size_t f = 1; f < bvh.motion.size(); ++f) {
    for (size_t c = 0; c < bvh.motion[f].size(); ++c) {
      EXPECT_LT(std::fabs(bvh.motion[f][c] - bvh.motion[f - 1][c]), 45)
          << "frame " << f << " channel " << c;
    }
  }
}

TEST_F(BvhExportTest, ReportsProgressAndStopsWhenAsked) {
  timeline_ = Spell("Hello", alphabet_).timeline;
  const int frames = BvhFrameCount(timeline_.Duration(), 60);
  int64_t last_done = -1, last_total = -1;
  const BvhMotion motion = BuildBvh(model_, timeline_, {}, [&](int64_t done, int64_t total) {
    EXPECT_GT(done, last_done);
    last_done = done;
    last_total = total;
    return true;
  });
  EXPECT_TRUE(motion.complete);
  EXPECT_EQ(last_done, frames);
  EXPECT_EQ(last_total, frames);
  const BvhMotion stopped = BuildBvh(model_, timeline_, {}, [](int64_t, int64_t) { return false; });
  EXPECT_FALSE(stopped.complete);
  EXPECT_TRUE(stopped.text.empty());
  EXPECT_EQ(Export("Hello").text, motion.text) << "the same input, the same bytes";
}

TEST_F(BvhExportTest, WritesWholeOrNotAtAllAndNamesThePath) {
  const std::string text = Export("Hi").text;
  const testing::TempDir temp;
  ASSERT_FALSE(WriteBvh(temp.File("hi.bvh"), text).HasErrors());
  EXPECT_EQ(testing::ReadAll(temp.File("hi.bvh")), text);

  const Problems bad = WriteBvh(temp.File("hi.bvhx"), text);
  ASSERT_TRUE(bad.HasErrors());
  EXPECT_NE(bad.ToString().find(temp.File("hi.bvhx")), std::string::npos) << bad.ToString();
  EXPECT_NE(bad.ToString().find("must end in .bvh"), std::string::npos);

  const std::string nowhere = temp.File("no/such/folder/hi.bvh");
  const Problems unwritable = WriteBvh(nowhere, text);
  ASSERT_TRUE(unwritable.HasErrors());
  EXPECT_NE(unwritable.ToString().find(nowhere), std::string::npos) << unwritable.ToString();

  // A read-only file keeps its bytes (even for root), and nothing is left
  // beside it.
  const std::string locked = temp.File("locked.bvh");
  testing::WriteAll(locked, "old");
  chmod(locked.c_str(), 0444);
  EXPECT_TRUE(WriteBvh(locked, text).HasErrors());
  EXPECT_EQ(testing::ReadAll(locked), "old");
  EXPECT_EQ(testing::ListDir(temp.path()).size(), 4u) << ". .. hi.bvh locked.bvh";
}

}  // namespace
}  // namespace dactyl
