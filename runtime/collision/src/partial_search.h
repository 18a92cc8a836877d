// SPDX-License-Identifier: MIT
// The search for partial releases of the ordered pairs whose direct
// transition collides: which chains to move aside, how far toward the
// release, and with what stagger, proven free by the sweep. All pairs are
// searched together, so that the sweep's batches stay full. Private to
// dactyl_collision (SuggestReleases calls it).
#ifndef DACTYL_COLLISION_SRC_PARTIAL_SEARCH_H_
#define DACTYL_COLLISION_SRC_PARTIAL_SEARCH_H_

#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/motion/partial_release.h"
#include "dactyl/motion/timing.h"
#include "transition_sweep.h"

namespace dactyl::internal {

// The options tried for each set of chains (the search orders them by
// cost): how far toward the release, where, and the stagger.
struct ViaOption {
  float via, at;
  Stagger stagger;
};
const std::vector<ViaOption>& ViaOptions();

// What a way from one letter to the next costs: its time at speed 1, then
// how much it moves (each DOF's travel in seconds of its speed, summed).
struct Cost {
  float seconds = 0, motion = 0;
  bool operator<(const Cost& o) const {
    return seconds != o.seconds ? seconds < o.seconds : motion < o.motion;
  }
};

// The rounds of the search: at most kChainRounds to find the chains, then
// up to kOptionRounds of kOptionsPerRound candidates a pair.
inline constexpr int kChainRounds = 5;
inline constexpr int kOptionRounds = 8;
inline constexpr int kOptionsPerRound = 2;

// One pair to search: its ends (prepared), the first letter's release, a
// contact of its direct path, and what the whole release costs.
struct PartialRequest {
  const SweepEnd* hold;
  const Phase* release;
  const SweepEnd* next;
  Contact first;
  Cost limit;
};

struct PartialResult {
  bool found = false;
  PartialRelease partial;
  float seconds = 0;  // hold -> via -> next at speed 1.
  int swept = 0;      // Candidates swept.
};

class PartialSearch {
 public:
  // All must outlive the search.
  PartialSearch(const HandModel& model, const CollisionModel& collisions,
                TransitionSweeper* sweeper, const TimingSettings& timing, float tolerance);

  // For each request, a partial release proven free that costs less than
  // its limit. The chains first: those in contact on the direct path, moved
  // all the way toward the release (the strongest option), and then with
  // the chains each try still hits, until the set is free (or adds
  // nothing). Then every option for every non-empty part of that set that
  // is cheaper than what was found, cheapest first, kOptionsPerRound at a
  // time: the first free one is the cheapest free option of those parts.
  // Where the rounds run out, the strongest option stays.
  std::vector<PartialResult> Find(const std::vector<PartialRequest>& requests);

  // The chains of capsule pair contact `c` (palm and forearm have none).
  ChainMask ChainsOf(const Contact& c) const;
  float Seconds(const Phase& a, const Phase& b) const {
    return TransitionDuration(a, b, pace_, min_transition_);
  }
  // Each DOF's travel a -> via -> b, in seconds at its speed, summed.
  float Motion(const Phase& a, const Phase& via, const Phase& b) const;
  // The time of hold -> via -> next (as ViaLegDurations gives it) and its
  // motion.
  Cost CostOf(const Phase& hold, const Phase& via, const Phase& next) const;

 private:
  // Sweeps hold -> via -> next for each of `tries` (its request and via
  // pose); (*hit)[k] gets the chains of try k's contacts, and whether it
  // collides comes back in (*collides)[k].
  struct Try {
    int request;
    Phase via;
  };
  void SweepTries(const std::vector<PartialRequest>& requests, const std::vector<Try>& tries,
                  std::vector<char>* collides, std::vector<ChainMask>* hit);

  TransitionSweeper* sweeper_;
  int hit_wanted_ = 1;  // SweepTries must give the chains each try hits.
  DofPace pace_;
  float min_transition_;
  float tolerance_;
  std::vector<ChainMask> capsule_chain_;  // Per capsule.
  std::vector<std::vector<SweptContact>> contacts_;
};

}  // namespace dactyl::internal

#endif  // DACTYL_COLLISION_SRC_PARTIAL_SEARCH_H_
