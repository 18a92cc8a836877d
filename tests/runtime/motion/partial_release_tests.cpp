// SPDX-License-Identifier: MIT
// Partial releases: the via pose, the legs' timing, and what the speller
// plays for a partial pair.
#include "dactyl/motion/partial_release.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dactyl/model/dof.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

constexpr int kIndexFlex = static_cast<int>(Dof::kIndex1x);
constexpr int kThumbFlex = static_cast<int>(Dof::kThumb2x);
constexpr int kWrist = static_cast<int>(Dof::kWristX);

Phase Filled(float value) {
  Phase p;
  for (int i = 0; i < kDofCount; ++i) p[i] = value;
  return p;
}

TEST(PartialReleaseTest, ChainsHaveTheirDofsAndNames) {
  int in_chains = 0;
  for (int i = 0; i < kDofCount; ++i) in_chains += ChainOfDof(i).has_value();
  EXPECT_EQ(in_chains, 16);  // All but the hand's place and the wrist.
  EXPECT_EQ(ChainOfDof(kThumbFlex), Chain::kThumb);
  EXPECT_EQ(ChainOfDof(static_cast<int>(Dof::kPinky1z)), Chain::kPinky);
  EXPECT_FALSE(ChainOfDof(kWrist).has_value());
  EXPECT_EQ(ChainListText(ChainBit(Chain::kRing) | ChainBit(Chain::kThumb)), "thumb ring");
  EXPECT_EQ(FindChain("middle"), Chain::kMiddle);
  EXPECT_FALSE(FindChain("Middle").has_value());
  EXPECT_EQ(FindStagger("late"), Stagger::kLate);
}

// Outside the chains every DOF is on the straight path; a chain DOF is
// `via` of the way from where its stagger puts it toward the release.
TEST(PartialReleaseTest, ViaPoseMovesOnlyTheChainsAside) {
  const Phase hold = Filled(0), next = Filled(40), release = Filled(-20);
  PartialRelease p{ChainBit(Chain::kIndex), 0.5f, 0.25f, Stagger::kNone};
  Phase via = ViaPose(hold, release, next, p);
  EXPECT_FLOAT_EQ(via[kWrist], 10);      // A quarter of the way.
  EXPECT_FLOAT_EQ(via[kThumbFlex], 10);  // Not in the chains.
  EXPECT_FLOAT_EQ(via[kIndexFlex], (10 + -20) / 2.f);
  p.stagger = Stagger::kLate;
  via = ViaPose(hold, release, next, p);
  EXPECT_FLOAT_EQ(via[kIndexFlex], (0 + -20) / 2.f);
  p.stagger = Stagger::kEarly;
  p.via = 0;
  via = ViaPose(hold, release, next, p);
  EXPECT_FLOAT_EQ(via[kIndexFlex], 40);  // Already there.
  EXPECT_FLOAT_EQ(via[kWrist], 10);
}

TEST(PartialReleaseTest, TheFloorIsTheWholeTransitions) {
  const DofPace pace = SecondsPerUnit(TimingSettings{});  // 400 deg/s.
  Phase hold, via, next;
  via[kIndexFlex] = 40;  // 0.1 s there, 0.1 s back.
  ViaLegs legs = ViaLegDurations(hold, via, next, pace, 0.08f);
  EXPECT_FLOAT_EQ(legs.first, 0.1f);
  EXPECT_FLOAT_EQ(legs.second, 0.1f);
  via[kIndexFlex] = 4;  // 0.01 s each: stretched to 0.08 together.
  legs = ViaLegDurations(hold, via, next, pace, 0.08f);
  EXPECT_FLOAT_EQ(legs.first, 0.04f);
  EXPECT_FLOAT_EQ(legs.Total(), 0.08f);
  legs = ViaLegDurations(hold, hold, hold, pace, 0.08f);
  EXPECT_FLOAT_EQ(legs.first, 0.04f);
  EXPECT_FLOAT_EQ(legs.second, 0.04f);
}

class PartialSpellTest : public ::testing::Test {
 protected:
  void SetUp() override {
    alphabet_ = testing::LoadFixture();
    partial_ = {ChainBit(Chain::kThumb) | ChainBit(Chain::kIndex), 0.5f, 0.5f, Stagger::kLate};
    alphabet_.release_table.SetPartial("A", "C", partial_);
  }
  const Gesture& G(const char* name) const {
    return alphabet_.letters[alphabet_.FindLetter(name)].gesture;
  }
  Alphabet alphabet_;
  PartialRelease partial_;
};

// A -> C: hold, the via pose (a stop of no length), then C's first phase,
// each leg timed by the paper's rule.
TEST_F(PartialSpellTest, PlaysTheViaPoseBetweenTheLetters) {
  for (const float speed : {0.25f, 1.f, 3.f}) {
    const Timeline t = Spell("AC", alphabet_, {speed}).timeline;
    ASSERT_EQ(t.letters.size(), 2u);
    const TimelineLetter& a = t.letters[0];
    EXPECT_FALSE(a.release_played);
    EXPECT_TRUE(a.partial);
    EXPECT_EQ(a.partial_chains, partial_.chains);
    const TimelineKey& via = t.keys[t.letters[1].first_key - 1];
    const Phase expected =
        ViaPose(G("A").Hold(), G("A").Release(), G("C").phases.front(), partial_);
    EXPECT_EQ(via.pose, expected);
    EXPECT_TRUE(via.stop);  // Eased into and out of: no jump in velocity.
    EXPECT_EQ(via.letter, 0);
    const ViaLegs legs =
        ViaLegDurations(G("A").Hold(), expected, G("C").phases.front(),
                        SecondsPerUnit(alphabet_.timing), alphabet_.timing.min_transition);
    EXPECT_NEAR(via.time - a.hold_end, legs.first / speed, 1e-5);
    EXPECT_NEAR(t.keys[t.letters[1].first_key].time - via.time, legs.second / speed, 1e-5);
    EXPECT_NEAR(a.end, via.time, 1e-6);
    // Sampled, the hand passes the via pose with zero velocity: in the
    // last and the first 1 % of the legs it moves less than 0.1 % of them
    // (a corner at speed would move 1 %).
    const Phase& hold = t.keys[t.letters[1].first_key - 2].pose;
    const Phase& next = t.keys[t.letters[1].first_key].pose;
    const float first = via.time - a.hold_end, second = legs.second / speed;
    Phase before, after;
    SampleTimeline(t, via.time - 0.01f * first, &before);
    SampleTimeline(t, via.time + 0.01f * second, &after);
    for (int i = 0; i < kDofCount; ++i) {
      EXPECT_LE(std::fabs(before[i] - via.pose[i]),
                1e-3f * std::fabs(hold[i] - via.pose[i]) + 1e-4f)
          << i;
      EXPECT_LE(std::fabs(after[i] - via.pose[i]), 1e-3f * std::fabs(next[i] - via.pose[i]) + 1e-4f)
          << i;
    }
  }
}

// Every other pair plays as before; always-play and always-skip ignore the
// partial entry.
TEST_F(PartialSpellTest, OnlyItsPairAndOnlyFromTheTable) {
  const Timeline ca = Spell("CA", alphabet_).timeline;
  EXPECT_TRUE(ca.letters[0].release_played);
  EXPECT_FALSE(ca.letters[0].partial);
  SpellOptions play;
  play.releases = SpellOptions::Releases::kAlwaysPlay;
  EXPECT_TRUE(Spell("AC", alphabet_, play).timeline.letters[0].release_played);
  SpellOptions skip;
  skip.releases = SpellOptions::Releases::kAlwaysSkip;
  const Timeline direct = Spell("AC", alphabet_, skip).timeline;
  EXPECT_FALSE(direct.letters[0].partial);
  const Timeline partial = Spell("AC", alphabet_).timeline;
  EXPECT_EQ(partial.keys.size(), direct.keys.size() + 1);
  // The last letter of the text still plays its whole release.
  EXPECT_TRUE(partial.letters[1].release_played);
}

// Between words the pause is made at the hold, and the partial release
// follows it: the hand never waits half-way.
TEST_F(PartialSpellTest, APauseIsMadeAtTheHoldNotOnTheWay) {
  const Timeline t = Spell("A C", alphabet_).timeline;
  const TimelineLetter& a = t.letters[0];
  ASSERT_TRUE(a.partial);
  const TimelineKey& via = t.keys[t.letters[1].first_key - 1];
  const TimelineKey& before = t.keys[t.letters[1].first_key - 2];
  EXPECT_EQ(before.pose, G("A").Hold());
  EXPECT_NEAR(before.time - a.hold_end, alphabet_.timing.word_pause, 1e-5);
  EXPECT_GT(via.time, before.time);
}

}  // namespace
}  // namespace dactyl
