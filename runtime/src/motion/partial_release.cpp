// SPDX-License-Identifier: MIT
#include "dactyl/motion/partial_release.h"

#include <algorithm>
#include <array>

#include "dactyl/model/dof.h"

namespace dactyl {
namespace {

constexpr std::array<std::string_view, kChainCount> kChainNames = {"thumb", "index", "middle",
                                                                   "ring", "pinky"};
constexpr std::array<std::string_view, 3> kStaggerNames = {"none", "late", "early"};

}  // namespace

std::string_view ChainName(Chain chain) { return kChainNames[static_cast<int>(chain)]; }

std::optional<Chain> FindChain(std::string_view name) {
  for (int i = 0; i < kChainCount; ++i) {
    if (kChainNames[i] == name) return static_cast<Chain>(i);
  }
  return std::nullopt;
}

std::optional<Chain> ChainOfDof(int dof) {
  switch (static_cast<Dof>(dof)) {
    case Dof::kThumb1x:
    case Dof::kThumb1y:
    case Dof::kThumb1z:
    case Dof::kThumb2x:
      return Chain::kThumb;
    case Dof::kIndex1z:
    case Dof::kIndex1x:
    case Dof::kIndex2x:
      return Chain::kIndex;
    case Dof::kMiddle1z:
    case Dof::kMiddle1x:
    case Dof::kMiddle2x:
      return Chain::kMiddle;
    case Dof::kRing1z:
    case Dof::kRing1x:
    case Dof::kRing2x:
      return Chain::kRing;
    case Dof::kPinky1z:
    case Dof::kPinky1x:
    case Dof::kPinky2x:
      return Chain::kPinky;
    default:
      return std::nullopt;
  }
}

std::string ChainListText(ChainMask chains) {
  std::string text;
  for (int i = 0; i < kChainCount; ++i) {
    if ((chains & ChainBit(static_cast<Chain>(i))) == 0) continue;
    if (!text.empty()) text += ' ';
    text += kChainNames[i];
  }
  return text;
}

std::string_view StaggerName(Stagger stagger) { return kStaggerNames[static_cast<int>(stagger)]; }

std::optional<Stagger> FindStagger(std::string_view name) {
  for (int i = 0; i < static_cast<int>(kStaggerNames.size()); ++i) {
    if (kStaggerNames[i] == name) return static_cast<Stagger>(i);
  }
  return std::nullopt;
}

Phase ViaPose(const Phase& hold, const Phase& release, const Phase& next,
              const PartialRelease& partial) {
  // Each DOF's chain bit (0 for the hand place and the wrist), once.
  static const std::array<ChainMask, kDofCount> chain_bits = [] {
    std::array<ChainMask, kDofCount> bits{};
    for (int i = 0; i < kDofCount; ++i) {
      const std::optional<Chain> chain = ChainOfDof(i);
      bits[i] = chain ? ChainBit(*chain) : 0;
    }
    return bits;
  }();
  Phase via;
  for (int i = 0; i < kDofCount; ++i) {
    const float straight = hold[i] + (next[i] - hold[i]) * partial.at;
    if ((partial.chains & chain_bits[i]) == 0) {
      via[i] = straight;
      continue;
    }
    const float from = partial.stagger == Stagger::kLate    ? hold[i]
                       : partial.stagger == Stagger::kEarly ? next[i]
                                                            : straight;
    via[i] = from + (release[i] - from) * partial.via;
  }
  return via;
}

ViaLegs ViaLegDurations(const Phase& hold, const Phase& via, const Phase& next, const DofPace& pace,
                        float min_transition) {
  ViaLegs legs{TransitionDuration(hold, via, pace, 0), TransitionDuration(via, next, pace, 0), 0};
  const float sum = legs.first + legs.second;
  legs.total = std::max(sum, min_transition);
  if (sum >= min_transition) return legs;
  if (sum <= 0) return {min_transition / 2, min_transition / 2, legs.total};
  const float stretch = min_transition / sum;
  return {legs.first * stretch, legs.second * stretch, legs.total};
}

}  // namespace dactyl
