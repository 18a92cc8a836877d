// SPDX-License-Identifier: MIT
// A partial release: the third way from one letter's hold to the next
// letter, between going straight there and playing the whole release.
//
// Only some chains (the thumb, a finger) leave the straight path: they pass
// through a via pose on the way, part of the way toward the first letter's
// release values, and may start late or arrive early (stagger); every other
// DOF goes straight to the next letter. The hand eases into the via pose
// and out of it, so no DOF changes speed abruptly there, and each leg is a
// straight path in pose space: what the swept collision check proves free
// is what is played, at any speed (a speed scales time, not the path).
#ifndef DACTYL_MOTION_PARTIAL_RELEASE_H_
#define DACTYL_MOTION_PARTIAL_RELEASE_H_

#include <optional>
#include <string>
#include <string_view>

#include "dactyl/model/phase.h"
#include "dactyl/motion/timing.h"

namespace dactyl {

// The five kinematic chains a partial release can move aside.
enum class Chain : int { kThumb, kIndex, kMiddle, kRing, kPinky };
inline constexpr int kChainCount = 5;

// A set of chains, one bit per Chain.
using ChainMask = unsigned;
constexpr ChainMask ChainBit(Chain chain) { return 1u << static_cast<int>(chain); }
inline constexpr ChainMask kAllChains = (1u << kChainCount) - 1;

std::string_view ChainName(Chain chain);  // "thumb", "index", ...
std::optional<Chain> FindChain(std::string_view name);
// The chain DOF `dof` belongs to, or nothing (hand place and wrist).
std::optional<Chain> ChainOfDof(int dof);
// "thumb index" (in chain order); "" for none.
std::string ChainListText(ChainMask chains);

// When the chains move, against the rest of the hand.
enum class Stagger {
  kNone,   // Together with the rest.
  kLate,   // They wait: at the via pose they have not yet moved toward the
           // next letter.
  kEarly,  // They lead: at the via pose they are already at the next letter.
};
std::string_view StaggerName(Stagger stagger);  // "none", "late", "early"
std::optional<Stagger> FindStagger(std::string_view name);

struct PartialRelease {
  ChainMask chains = 0;  // Never empty in a valid entry.
  // How far toward the release values the chains are at the via pose:
  // 0 none (a pure stagger), 1 the release values themselves.
  float via = 1;
  // Where the via pose is: how far the rest of the hand has come from the
  // hold toward the next letter there (kMinViaAt..kMaxViaAt).
  float at = 0.5f;
  Stagger stagger = Stagger::kNone;

  bool operator==(const PartialRelease& o) const {
    return chains == o.chains && via == o.via && at == o.at && stagger == o.stagger;
  }
  bool operator!=(const PartialRelease& o) const { return !(*this == o); }
};

// Every chain all the way to the release values, half way: what an
// author's partial release starts from when none was found for the pair.
inline constexpr PartialRelease kEveryChainToTheRelease{kAllChains, 1, 0.5f, Stagger::kNone};

inline constexpr float kMinViaAt = 0.05f;
inline constexpr float kMaxViaAt = 0.95f;

// The via pose between `hold` and `next` (the next letter's first phase),
// with `release` the first letter's release phase: every DOF outside the
// chains at `at` of the way from hold to next; each chain DOF at `via` of
// the way from where its stagger puts it (hold, that same point, or next)
// toward its release value. Inside the DOF limits when the three are.
Phase ViaPose(const Phase& hold, const Phase& release, const Phase& next,
              const PartialRelease& partial);

// The two legs' durations, hold -> via and via -> next, at speed 1: each
// by the paper's rule (the largest single-DOF difference) without the
// floor, which applies to the transition as a whole (the via pose is not a
// phase the hand rests in): legs shorter than min_transition together are
// stretched in proportion to reach it.
struct ViaLegs {
  float first = 0, second = 0;
  // max(the two legs' own durations together, min_transition): what the
  // partial search costs a candidate at, to the last bit.
  float total = 0;
  float Total() const { return total; }
};
ViaLegs ViaLegDurations(const Phase& hold, const Phase& via, const Phase& next, const DofPace& pace,
                        float min_transition);

}  // namespace dactyl

#endif  // DACTYL_MOTION_PARTIAL_RELEASE_H_
