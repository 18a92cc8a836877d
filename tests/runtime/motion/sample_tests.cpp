// SPDX-License-Identifier: MIT
#include "dactyl/motion/sample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

class SampleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    alphabet_ = testing::LoadFixture();
    timeline_ = Spell("HELLO JOB", alphabet_).timeline;
    ASSERT_GT(timeline_.keys.size(), 10u);
  }
  Alphabet alphabet_;
  Timeline timeline_;
};

void ExpectPoseNear(const Phase& a, const Phase& b, float tolerance) {
  for (int d = 0; d < kDofCount; ++d) {
    EXPECT_NEAR(a[d], b[d], tolerance) << GetDofInfo(d).name;
  }
}

TEST_F(SampleTest, KeyTimesGiveTheKeyPoses) {
  Phase pose;
  for (const TimelineKey& k : timeline_.keys) {
    SampleTimeline(timeline_, k.time, &pose);
    ExpectPoseNear(pose, k.pose, 1e-4f);
  }
}

TEST_F(SampleTest, EveryDofStaysBetweenItsTwoKeys) {
  Phase pose;
  const auto& keys = timeline_.keys;
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    for (int step = 1; step < 10; ++step) {
      const float t = keys[k].time + (keys[k + 1].time - keys[k].time) * step / 10;
      SampleTimeline(timeline_, t, &pose);
      for (int d = 0; d < kDofCount; ++d) {
        const float lo = std::min(keys[k].pose[d], keys[k + 1].pose[d]);
        const float hi = std::max(keys[k].pose[d], keys[k + 1].pose[d]);
        ASSERT_GE(pose[d], lo - 1e-4f);
        ASSERT_LE(pose[d], hi + 1e-4f);
      }
    }
  }
}

TEST_F(SampleTest, TheHandIsStillDuringAHold) {
  const TimelineLetter& h = timeline_.letters[0];
  Phase a, b;
  SampleTimeline(timeline_, h.hold_start + 0.001f, &a);
  SampleTimeline(timeline_, h.hold_end - 0.001f, &b);
  ExpectPoseNear(a, b, 0);
  ExpectPoseNear(a, alphabet_.letters[h.letter_id].gesture.Hold(), 1e-6f);
}

TEST_F(SampleTest, MotionIsContinuousAndStopsSmoothly) {
  Phase previous, pose;
  const float dt = 1.f / 1000;
  SampleTimeline(timeline_, 0, &previous);
  float worst = 0;
  for (float t = dt; t <= timeline_.Duration(); t += dt) {
    SampleTimeline(timeline_, t, &pose);
    for (int d = 0; d < kDofCount; ++d) {
      worst = std::max(worst, std::fabs(pose[d] - previous[d]));
    }
    previous = pose;
  }
  // The transition rule sets the average speed; easing peaks at 1.5 times
  // it (smoothstep's slope at the middle), never more.
  EXPECT_LE(worst, 1.5f * dt * alphabet_.timing.rotation_speed * 1.001f);
  EXPECT_GT(worst, 1.4f * dt * alphabet_.timing.rotation_speed);
  // Arriving at a hold, the speed falls to zero.
  const TimelineLetter& e = timeline_.letters[1];
  Phase near, at;
  SampleTimeline(timeline_, e.hold_start - 0.001f, &near);
  SampleTimeline(timeline_, e.hold_start, &at);
  for (int d = 0; d < kDofCount; ++d) EXPECT_NEAR(near[d], at[d], 0.01f);
}

TEST_F(SampleTest, ReportsTheLetterAndPhaseTheHandIsAtOrMovingToward) {
  Phase pose;
  const auto& l = timeline_.letters;
  TimelineSample s = SampleTimeline(timeline_, 0, &pose);
  EXPECT_EQ(s.letter, 0);
  EXPECT_EQ(s.phase, 0);
  s = SampleTimeline(timeline_, (l[1].start + l[1].hold_start) / 2, &pose);
  EXPECT_EQ(s.letter, 1);
  s = SampleTimeline(timeline_, (l[1].hold_start + l[1].hold_end) / 2, &pose);
  EXPECT_EQ(s.letter, 1);
  EXPECT_EQ(s.phase, alphabet_.letters[l[1].letter_id].gesture.HoldIndex());
  s = SampleTimeline(timeline_, timeline_.Duration() + 5, &pose);
  EXPECT_EQ(s.letter, static_cast<int>(l.size()) - 1);
  ExpectPoseNear(pose, timeline_.keys.back().pose, 0);
  s = SampleTimeline(timeline_, -3, &pose);
  ExpectPoseNear(pose, timeline_.keys.front().pose, 0);
}

TEST_F(SampleTest, SamplerAgreesWithBinarySearchForwardAndBackward) {
  TimelineSampler sampler(timeline_);
  std::mt19937 rng(3);
  Phase a, b;
  float t = 0;
  for (int i = 0; i < 5000; ++i) {
    // Mostly forward, sometimes a jump back (scrubbing).
    t = i % 97 == 0 ? std::uniform_real_distribution<float>(0, timeline_.Duration())(rng)
                    : t + 0.004f;
    const TimelineSample sa = sampler.Sample(t, &a);
    const TimelineSample sb = SampleTimeline(timeline_, t, &b);
    ASSERT_EQ(sa.letter, sb.letter) << t;
    ASSERT_EQ(sa.phase, sb.phase) << t;
    ExpectPoseNear(a, b, 0);
  }
}

TEST(SampleEmptyTest, EmptyTimelineGivesTheRestPose) {
  Timeline empty;
  Phase pose;
  pose[Dof::kWristX] = 30;
  const TimelineSample s = SampleTimeline(empty, 1, &pose);
  EXPECT_EQ(s.letter, -1);
  EXPECT_EQ(pose, Phase{});
  TimelineSampler sampler(empty);
  EXPECT_EQ(sampler.Sample(0, &pose).letter, -1);
}

}  // namespace
}  // namespace dactyl
