// SPDX-License-Identifier: MIT
#include "dactyl/alphabet_collisions.h"

#include <cstdio>

#include "dactyl/file_util.h"
#include "dactyl/forward_kinematics.h"
#include "dactyl/speller.h"

namespace dactyl {
namespace {

// The swept contacts of the transition from letter 0 to letter 1 of a
// two-letter timeline: from the first's hold to the second's first phase.
std::vector<SweptContact> SweepTransition(const CollisionModel& collisions,
                                          const HandModel& model,
                                          const Timeline& timeline,
                                          float tolerance) {
  float end = timeline.letters[1].hold_start;
  for (const TimelineKey& k : timeline.keys) {
    if (k.letter == 1 && k.phase == 0) {
      end = k.time;
      break;
    }
  }
  return SweepTimeline(collisions, model, timeline, timeline.letters[0].hold_end,
                       end, tolerance);
}

}  // namespace

std::string DescribeContact(const CollisionModel& collisions, const Contact& c) {
  char depth[32];
  std::snprintf(depth, sizeof depth, "%.1f mm", c.depth * 1000);
  return collisions.capsules()[c.capsule_a].name + " / " +
         collisions.capsules()[c.capsule_b].name + " " + depth;
}

Problems CheckHoldCollisions(const Alphabet& alphabet, const HandModel& model,
                             const std::string& dir, float tolerance) {
  Problems problems;
  const CollisionModel collisions(model);
  std::vector<Transform> nodes(model.node_count());
  std::vector<Contact> contacts;
  for (const Letter& letter : alphabet.letters) {
    if (!letter.loaded) continue;
    ComputeForwardKinematics(model, letter.gesture.Hold(), nodes.data(),
                             model.node_count());
    collisions.Check(nodes.data(), tolerance, &contacts);
    for (const Contact& c : contacts) {
      problems.AddWarning(JoinPath(dir, letter.file), 0,
                          "hold phase: parts pass through each other: " +
                              DescribeContact(collisions, c));
    }
  }
  return problems;
}

std::vector<ReleaseSuggestion> SuggestReleases(const Alphabet& alphabet,
                                               const HandModel& model,
                                               float tolerance) {
  const CollisionModel collisions(model);
  std::vector<ReleaseSuggestion> out;
  const int n = static_cast<int>(alphabet.letters.size());
  SpellOptions direct, released;
  direct.releases = SpellOptions::Releases::kAlwaysSkip;
  released.releases = SpellOptions::Releases::kAlwaysPlay;
  for (int a = 0; a < n; ++a) {
    if (!alphabet.letters[a].loaded) continue;
    for (int b = 0; b < n; ++b) {
      if (!alphabet.letters[b].loaded) continue;
      ReleaseSuggestion s;
      s.from = a;
      s.to = b;
      const std::vector<SweptContact> d = SweepTransition(
          collisions, model, SpellLetters({a, b}, alphabet, direct).timeline,
          tolerance);
      const std::vector<SweptContact> r = SweepTransition(
          collisions, model, SpellLetters({a, b}, alphabet, released).timeline,
          tolerance);
      s.direct_collides = !d.empty();
      s.release_collides = !r.empty();
      if (!d.empty()) s.direct_worst = d.front();
      if (!r.empty()) s.release_worst = r.front();
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace dactyl
