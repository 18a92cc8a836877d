// SPDX-License-Identifier: MIT
// Collisions of an alphabet's gestures: penetrations in hold phases, and
// for every ordered pair of letters whether the direct transition (release
// skipped) and the path through the release are free of them. The release
// table is tuned from the latter.
#ifndef DACTYL_COLLISION_ALPHABET_COLLISIONS_H_
#define DACTYL_COLLISION_ALPHABET_COLLISIONS_H_

#include <string>
#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"
#include "dactyl/progress.h"

namespace dactyl {

// A warning for every hold phase whose parts penetrate each other by more
// than `tolerance`, naming the parts and the depth in mm.
Problems CheckHoldCollisions(const Alphabet& alphabet, const HandModel& model,
                             const std::string& dir, float tolerance = kDefaultCollisionTolerance);

// The same for every phase of every gesture ("hold phase", "release
// phase", "phase 2"), and for the swept path from each phase to the next
// inside a gesture ("phase 1 -> hold phase: ... on the way"), which every
// spelling of the letter plays. `progress` counts the letters checked (of
// all, loaded or not); when it stops the check, the warnings found so far
// come back.
Problems CheckPhaseCollisions(const Alphabet& alphabet, const HandModel& model,
                              const std::string& dir, float tolerance = kDefaultCollisionTolerance,
                              const ProgressHook& progress = {});

// What the collision check says about one ordered pair.
struct ReleaseSuggestion {
  int from = -1, to = -1;         // Indices into Alphabet::letters.
  bool direct_collides = false;   // hold(from) -> first(to) without release.
  bool release_collides = false;  // The same through from's release phase.
  // The deepest contact found on each path, if any (the sweep stops at the
  // first contacts it finds: not always the deepest of the path; see
  // TransitionSweeper::set_first_contact_only). Its time is where on the path
  // it is: the fraction of hold(from) -> first(to) for the direct path;
  // 0 to 1 into the release and 1 to 2 from the release on for the other.
  SweptContact direct_worst;
  SweptContact release_worst;
  // Where the direct path collides, the partial release found free, if
  // any (with SuggestReleases' search_partial): the cheapest the search
  // tried, least time then least motion, among those faster than the
  // release (or any, when the release collides too).
  bool partial_found = false;
  PartialRelease partial;
  int partial_candidates = 0;  // How many it swept.
  // The time from hold(from) to first(to) at speed 1 each way, seconds
  // (partial_seconds when partial_found).
  float direct_seconds = 0, release_seconds = 0, partial_seconds = 0;
  // Skip the release where the direct transition is free.
  bool skip() const { return !direct_collides; }
  // What the suggestion plays: direct where it is free, else the partial
  // release found, else the whole release.
  TransitionKind kind() const {
    return skip()          ? TransitionKind::kDirect
           : partial_found ? TransitionKind::kPartial
                           : TransitionKind::kRelease;
  }
  float seconds() const {
    return skip() ? direct_seconds : partial_found ? partial_seconds : release_seconds;
  }
};

// Every ordered pair of loaded letters, in letter order. `progress` counts
// the paths swept (2 n^2 + n for n loaded letters, then once more for the
// partial search); when it stops the sweep, nothing comes back. With
// `search_partial`, every pair whose direct path collides gets a partial
// release searched (docs/collisions.md, "Partial releases").
std::vector<ReleaseSuggestion> SuggestReleases(const Alphabet& alphabet, const HandModel& model,
                                               float tolerance = kDefaultCollisionTolerance,
                                               const ProgressHook& progress = {},
                                               bool search_partial = true);

// "thumb_3 / index_2 4.1 mm" for a contact.
std::string DescribeContact(const CollisionModel& collisions, const Contact& c);

// The same with where it is on its path (ReleaseSuggestion's times):
// "thumb_3 / index_2 4.1 mm, 40 % of the way" for the direct path,
// "..., 25 % of the way out of the release" for the path through it.
std::string DescribePathContact(const CollisionModel& collisions, const SweptContact& c,
                                bool through_release);

// "A -> B collides even through the release: <DescribePathContact>", for a
// suggestion whose release_collides is set.
std::string DescribeReleaseCollision(const Alphabet& alphabet, const CollisionModel& collisions,
                                     const ReleaseSuggestion& s);

}  // namespace dactyl

#endif  // DACTYL_COLLISION_ALPHABET_COLLISIONS_H_
