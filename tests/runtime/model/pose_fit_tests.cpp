// SPDX-License-Identifier: MIT
// Fitting a pose to hand landmarks: FK of random poses inside the limits
// -> landmarks, scaled, shifted and 2 mm noisy -> fit -> the same fingertip
// positions; and the landmark files' bad input.
#include "dactyl/model/pose_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dactyl/io/landmarks_io.h"
#include "random_poses.h"
#include "test_util.h"

namespace dactyl {
namespace {

float Distance(Vec3 a, Vec3 b) { return std::sqrt(Dot(a - b, a - b)); }

class PoseFitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    std::string error;
    ASSERT_TRUE(map_.Init(model_, &error)) << error;
  }
  Landmarks Of(const Phase& pose) {
    std::vector<Transform> nodes;
    return map_.Of(model_, pose, &nodes);
  }
  HandModel model_;
  LandmarkMap map_;
};

TEST_F(PoseFitTest, LandmarksSitOnTheJointsAndTips) {
  const Landmarks rest = Of(Phase{});
  // At rest the fingers point up: each finger's four landmarks climb.
  for (int f = 1; f < 5; ++f) {
    for (int k = 0; k < 3; ++k) EXPECT_LT(rest[4 * f + 1 + k].y, rest[4 * f + 2 + k].y) << f;
  }
  EXPECT_LT(rest[0].y, rest[5].y);  // The wrist below the knuckles.
  EXPECT_EQ(LandmarkName(0), "wrist");
  EXPECT_EQ(LandmarkName(8), "index_tip");
  EXPECT_EQ(LandmarkName(20), "pinky_tip");
  // The index tip is its distal segment's length beyond the DIP.
  const float distal = model_.nodes()[model_.FindNode("index_3")].length;
  EXPECT_NEAR(Distance(rest[8], rest[7]), distal, 1e-5);
}

// The issue's test: 40 random poses inside the limits, their landmarks at
// another scale and place with 2 mm of noise (the model's millimetres),
// fitted: every fingertip within 5 mm of where the pose put it.
TEST_F(PoseFitTest, RandomPosesComeBackWithinFiveMillimetres) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0, 0.002f / std::sqrt(3.f));
  int within = 0, total = 0;
  float worst = 0;
  for (const Phase& pose : testing::RandomPoses(40, 11)) {
    const Landmarks truth = Of(pose);
    const float scale = 3.7f;  // As if in other units.
    const Vec3 shift{0.4f, -1.2f, 2.5f};
    Landmarks observed;
    for (int i = 0; i < kLandmarkCount; ++i) {
      const Vec3 n{noise(rng), noise(rng), noise(rng)};
      observed[i] = (truth[i] + n) * scale + shift;
    }
    const PoseFit fit = FitPose(model_, map_, observed);
    const Landmarks fitted = Of(fit.pose);
    for (int tip : kTipLandmarks) {
      // The true tip, mapped as the fit maps the observed landmarks.
      const Vec3 expected = (truth[tip] * scale + shift) * fit.scale + fit.shift;
      const float d = Distance(fitted[tip], expected);
      worst = std::max(worst, d);
      within += d <= 0.005f;
      ++total;
    }
    EXPECT_TRUE(IsWithinLimits(fit.pose));
    EXPECT_NEAR(fit.scale, 1 / scale, 0.05f / scale);
  }
  EXPECT_EQ(within, total) << "worst fingertip " << worst * 1000 << " mm";
}

// A left hand's landmarks are the right hand's mirrored: read as "Left",
// the file gives the same fit.
TEST_F(PoseFitTest, ALeftHandIsMirroredOntoTheModel) {
  Phase pose;
  pose[Dof::kIndex1x] = 60;
  pose[Dof::kThumb1z] = 40;
  pose[Dof::kWristX] = 20;
  const Landmarks truth = Of(pose);
  std::string right = R"({"format": "dactyl-hand-landmarks", "version": 1, "space": "world",
  "handedness": "Right", "landmarks": [)";
  std::string left = R"({"format": "dactyl-hand-landmarks", "version": 1, "space": "world",
  "handedness": "Left", "landmarks": [)";
  for (int i = 0; i < kLandmarkCount; ++i) {
    // MediaPipe's axes: y down, z away from the camera.
    const Vec3 p = truth[i];
    char a[96], b[96];
    std::snprintf(a, sizeof a, "%s[%.6f, %.6f, %.6f]", i ? ", " : "", p.x, -p.y, -p.z);
    std::snprintf(b, sizeof b, "%s[%.6f, %.6f, %.6f]", i ? ", " : "", -p.x, -p.y, -p.z);
    right += a;
    left += b;
  }
  right += "]}";
  left += "]}";
  const Result<LandmarksFile> r = ParseLandmarks(right, "r.json");
  const Result<LandmarksFile> l = ParseLandmarks(left, "l.json");
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  ASSERT_TRUE(l.ok()) << l.problems.ToString();
  EXPECT_TRUE(l.value->left);
  for (int i = 0; i < kLandmarkCount; ++i) {
    EXPECT_NEAR(Distance(r.value->points[i], truth[i]), 0, 1e-5);
    EXPECT_NEAR(Distance(l.value->points[i], truth[i]), 0, 1e-5);
  }
  const PoseFit fit = FitPose(model_, map_, l.value->points);
  EXPECT_LT(fit.rms, 0.001f);
  EXPECT_NEAR(fit.pose[Dof::kIndex1x], 60, 2);
}

// Image coordinates: x by the width, y by the height, z on the width's
// scale; the fit does not mind the units.
TEST_F(PoseFitTest, ImageCoordinatesFitToo) {
  Phase pose;
  pose[Dof::kMiddle1x] = 80;
  pose[Dof::kMiddle2x] = 70;
  const Landmarks truth = Of(pose);
  std::string text = R"({"format": "dactyl-hand-landmarks", "version": 1, "space": "image",
  "image_size": [640, 480], "landmarks": [)";
  for (int i = 0; i < kLandmarkCount; ++i) {
    // In pixels on MediaPipe's axes (y down, z away), 2,000 px a metre.
    const Vec3 px{truth[i].x * 2000 + 320, -truth[i].y * 2000 + 400, -truth[i].z * 2000};
    char a[128];
    std::snprintf(a, sizeof a, "%s{\"x\": %.6f, \"y\": %.6f, \"z\": %.6f}", i ? ", " : "",
                  px.x / 640, px.y / 480, px.z / 640);
    text += a;
  }
  text += "]}";
  const Result<LandmarksFile> f = ParseLandmarks(text, "i.json");
  ASSERT_TRUE(f.ok()) << f.problems.ToString();
  const PoseFit fit = FitPose(model_, map_, f.value->points);
  EXPECT_LT(fit.rms, 0.001f);
  EXPECT_NEAR(fit.pose[Dof::kMiddle1x], 80, 3);
}

// Bad files: a clear message with the line, and no landmarks.
TEST(LandmarksFileTest, BadFilesSayWhatIsWrong) {
  std::string points;
  for (int i = 0; i < kLandmarkCount; ++i) {
    points += std::string(i ? ", " : "") + "[" + std::to_string(i) + ", " + std::to_string(i % 4) +
              ", 0]";
  }
  const std::string head = "{\"format\": \"dactyl-hand-landmarks\", \"version\": 1,\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "\"space\": \"world\"\n}", "l.json:1: error: 'landmarks' must be an array"},
      {head + "\"space\": \"world\",\n\"landmarks\": [[0, 0, 0], [1, 0, 0]]}",
       "l.json:3: error: 2 landmarks; MediaPipe Hands gives 21"},
      {head + "\"space\": \"world\",\n\"landmarks\": [" + points.substr(0, points.rfind(", [")) +
           "]}",
       "l.json:3: error: 20 landmarks; MediaPipe Hands gives 21"},
      {head + "\"space\": \"world\",\n\"landmarks\": [" + points.substr(0, points.rfind(", [")) +
           ",\n{\"x\": 1, \"y\": \"NaN\", \"z\": 0}]}",
       "l.json:4: error: landmark 20 (pinky_tip): 'y' is not a finite number (\"NaN\")"},
      {head + "\"space\": \"world\",\n\"landmarks\": [" + points.substr(0, points.rfind(", [")) +
           ",\n{\"x\": 1, \"y\": null, \"z\": 0}]}",
       "l.json:4: error: landmark 20 (pinky_tip): 'y' is not a finite number (null)"},
      {head + "\"space\": \"world\",\n\"landmarks\": [" + points.substr(0, points.rfind(", [")) +
           ",\n{\"x\": 1, \"z\": 0}]}",
       "l.json:4: error: landmark 20 (pinky_tip) must be {\"x\": .., \"y\": .., \"z\": ..}"},
      {head + "\"space\": \"camera\",\n\"landmarks\": [" + points + "]}",
       "l.json:2: error: 'space' must be \"world\""},
      {head + "\"space\": \"world\", \"handedness\": \"right\",\n\"landmarks\": [" + points + "]}",
       "l.json:2: error: 'handedness' must be \"Right\" or \"Left\""},
      {"{\"format\": \"dactyl-hand-map\", \"version\": 1}", "l.json:1: error: 'format' must be"},
      {"[1, 2]", "l.json:1: error:"},
  };
  for (const auto& [text, message] : cases) {
    const Result<LandmarksFile> r = ParseLandmarks(text, "l.json");
    EXPECT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.problems.ToString().rfind(message, 0), 0u)
        << "got: " << r.problems.ToString() << "\nwanted: " << message;
  }
  // All in one place.
  std::string same;
  for (int i = 0; i < kLandmarkCount; ++i) same += std::string(i ? ", " : "") + "[1, 1, 1]";
  const Result<LandmarksFile> r =
      ParseLandmarks(head + "\"space\": \"world\",\n\"landmarks\": [" + same + "]}", "l.json");
  EXPECT_EQ(r.problems.ToString(), "l.json:3: error: the landmarks are all in one place\n");
}

}  // namespace
}  // namespace dactyl
