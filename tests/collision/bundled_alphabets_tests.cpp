// SPDX-License-Identifier: MIT
// What every bundled alphabet must satisfy: it loads with no problems,
// every letter's gesture (and hold) differs from every other's, no phase
// and no path inside a gesture has parts passing through each other, and
// the release table is the collision suggestion with every played
// transition free (direct, partial or through the release).
#include <gtest/gtest.h>

#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"
#include "transition_sweep.h"

namespace dactyl {
namespace {

class BundledAlphabetTest : public ::testing::TestWithParam<const char*> {
 protected:
  std::string Dir() const { return testing::SourcePath(std::string("alphabets/") + GetParam()); }
};

TEST_P(BundledAlphabetTest, LoadsWithNoProblems) {
  const Result<Alphabet> a = LoadAlphabet(Dir());
  ASSERT_TRUE(a.ok()) << a.problems.ToString();
  EXPECT_TRUE(a.problems.empty()) << a.problems.ToString();
  for (const Letter& letter : a.value->letters) EXPECT_TRUE(letter.loaded) << letter.name;
}

TEST_P(BundledAlphabetTest, EveryGestureDiffersFromEveryOther) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  for (size_t i = 0; i < a.letters.size(); ++i) {
    for (size_t k = i + 1; k < a.letters.size(); ++k) {
      EXPECT_NE(a.letters[i].gesture, a.letters[k].gesture)
          << a.letters[i].name << " " << a.letters[k].name;
      EXPECT_NE(a.letters[i].gesture.Hold(), a.letters[k].gesture.Hold())
          << a.letters[i].name << " " << a.letters[k].name;
    }
  }
}

TEST_P(BundledAlphabetTest, NoPhaseHasPartsPassingThroughEachOther) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  const Problems p = CheckPhaseCollisions(a, testing::LoadBundledHand(), Dir());
  EXPECT_TRUE(p.empty()) << p.ToString();
}

// The table is the collision suggestion, and every transition it plays is
// free: skipped releases because the direct path is, played ones because
// the path through the release is, partial ones because both legs through
// the via pose are.
TEST_P(BundledAlphabetTest, TheTableIsTheSuggestion) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  const std::vector<ReleaseSuggestion> s = SuggestReleases(a, testing::LoadBundledHand());
  ASSERT_EQ(s.size(), a.letters.size() * a.letters.size());
  int full = 0;
  for (const ReleaseSuggestion& r : s) {
    const std::string& from = a.letters[r.from].name;
    const std::string& to = a.letters[r.to].name;
    const std::string pair = from + " -> " + to;
    const TransitionKind kind = a.release_table.Kind(from, to);
    EXPECT_EQ(kind, r.kind()) << pair << ": the table differs from the suggestion";
    if (kind == TransitionKind::kPartial && r.partial_found) {
      EXPECT_EQ(*a.release_table.Partial(from, to), r.partial) << pair;
      // The search's fast cost and the speller's legs give the same time,
      // to the last bit (release suggest's "time saved" is then 0 here).
      const Gesture& g = a.letters[r.from].gesture;
      const Phase& next = a.letters[r.to].gesture.phases.front();
      const Phase via = ViaPose(g.Hold(), g.Release(), next, r.partial);
      EXPECT_EQ(r.partial_seconds, ViaLegDurations(g.Hold(), via, next, SecondsPerUnit(a.timing),
                                                   a.timing.min_transition)
                                       .Total())
          << pair;
    }
    if (kind == TransitionKind::kDirect) EXPECT_FALSE(r.direct_collides) << pair;
    if (kind == TransitionKind::kRelease) EXPECT_FALSE(r.release_collides) << pair;
    full += kind == TransitionKind::kRelease;
  }
  // The bar: the whole release in at most 15 % of the pairs.
  EXPECT_LE(full, static_cast<int>(0.15 * s.size())) << full << " full releases";
}

// What the speller plays for every ordered pair, at the slowest, the usual
// and the fastest speed the player allows, swept as played (key to key),
// and sampled densely with the static check as a second opinion: no parts
// pass through each other anywhere from one hold to the next.
TEST_P(BundledAlphabetTest, EveryTransitionIsFreeAsPlayed) {
  const Alphabet a = *LoadAlphabet(Dir()).value;
  const HandModel& model = testing::LoadBundledHand();
  const CollisionModel collisions(model);
  std::vector<Transform> nodes(model.node_count());
  std::vector<Contact> contacts;
  const int n = static_cast<int>(a.letters.size());
  for (const float speed : {0.25f, 1.f, 3.f}) {
    SpellOptions options;
    options.speed = speed;
    for (int from = 0; from < n; ++from) {
      for (int to = 0; to < n; ++to) {
        const Timeline t = SpellLetters({from, to}, a, options).timeline;
        ASSERT_EQ(t.letters.size(), 2u);
        const float start = t.letters[0].hold_end, end = t.letters[1].hold_start;
        const std::string pair = a.letters[from].name + " -> " + a.letters[to].name;
        const std::vector<SweptContact> swept =
            SweepTimeline(collisions, model, t, start, end, kDefaultCollisionTolerance);
        EXPECT_TRUE(swept.empty()) << pair << " at speed " << speed << ": "
                                   << DescribeContact(collisions, swept.front().contact);
        if (speed != 1) continue;  // The same path: sampled once.
        constexpr int kSamples = 64;
        for (int k = 0; k <= kSamples; ++k) {
          Phase pose;
          SampleTimeline(t, start + (end - start) * k / kSamples, &pose);
          ComputeForwardKinematics(model, pose, nodes.data(), model.node_count());
          collisions.Check(nodes.data(), kDefaultCollisionTolerance, &contacts);
          EXPECT_TRUE(contacts.empty()) << pair << " at " << k << "/" << kSamples << ": "
                                        << DescribeContact(collisions, contacts.front());
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, BundledAlphabetTest,
                         ::testing::Values("international", "german"));

}  // namespace
}  // namespace dactyl
