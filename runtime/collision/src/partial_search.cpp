// SPDX-License-Identifier: MIT
#include "partial_search.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace dactyl::internal {

const std::vector<ViaOption>& ViaOptions() {
  static const std::vector<ViaOption> options = [] {
    std::vector<ViaOption> o;
    for (float via : {0.25f, 0.5f, 0.75f, 1.f}) {
      for (float at : {0.3f, 0.5f, 0.7f}) o.push_back({via, at, Stagger::kNone});
    }
    for (Stagger stagger : {Stagger::kLate, Stagger::kEarly}) {
      for (float via : {0.f, 0.5f, 1.f}) {
        for (float at : {0.3f, 0.5f, 0.7f}) o.push_back({via, at, stagger});
      }
    }
    return o;
  }();
  return options;
}

PartialSearch::PartialSearch(const HandModel& model, const CollisionModel& collisions,
                             TransitionSweeper* sweeper, const TimingSettings& timing,
                             float tolerance)
    : sweeper_(sweeper),
      pace_(SecondsPerUnit(timing)),
      min_transition_(timing.min_transition),
      tolerance_(tolerance) {
  // A capsule's chain: that of the DOFs that move its node (the palm's
  // and the forearm's belong to none).
  for (const CollisionCapsule& c : collisions.capsules()) {
    ChainMask chain = 0;
    for (const Channel& channel : model.nodes()[c.node].channels) {
      if (const std::optional<Chain> of = ChainOfDof(channel.dof)) chain |= ChainBit(*of);
    }
    capsule_chain_.push_back(chain);
  }
}

ChainMask PartialSearch::ChainsOf(const Contact& c) const {
  return capsule_chain_[c.capsule_a] | capsule_chain_[c.capsule_b];
}

float PartialSearch::Motion(const Phase& a, const Phase& via, const Phase& b) const {
  return CostOf(a, via, b).motion;
}

Cost PartialSearch::CostOf(const Phase& hold, const Phase& via, const Phase& next) const {
  // ViaLegDurations' total and the motion in one pass (the search costs
  // tens of thousands of candidates): the same products and the same
  // max, so the same float.
  float first = 0, second = 0, motion = 0;
  for (int i = 0; i < kDofCount; ++i) {
    const float in = std::fabs(via[i] - hold[i]) * pace_[i];
    const float out = std::fabs(next[i] - via[i]) * pace_[i];
    first = std::max(first, in);
    second = std::max(second, out);
    motion += in + out;
  }
  return {std::max(first + second, min_transition_), motion};
}

void PartialSearch::SweepTries(const std::vector<PartialRequest>& requests,
                               const std::vector<Try>& tries, std::vector<char>* collides,
                               std::vector<ChainMask>* hit) {
  std::vector<Phase> poses;
  poses.reserve(tries.size());
  for (const Try& t : tries) poses.push_back(t.via);
  const std::vector<SweepEnd> vias = sweeper_->Prepare(poses);
  collides->assign(tries.size(), 0);
  hit->assign(tries.size(), 0);
  std::vector<TransitionSweeper::Path> paths;
  std::vector<size_t> swept;  // The tries whose legs are swept.
  paths.reserve(2 * tries.size());
  for (size_t k = 0; k < tries.size(); ++k) {
    // A via pose in contact itself needs no sweep when its chains are
    // not asked for.
    if (hit_wanted_ == 0 && vias[k].least < -tolerance_) {
      (*collides)[k] = 1;
      continue;
    }
    const PartialRequest& r = requests[tries[k].request];
    paths.push_back({r.hold, &vias[k]});
    paths.push_back({&vias[k], r.next});
    swept.push_back(k);
  }
  sweeper_->SweepMany(paths, tolerance_, &contacts_);
  for (size_t i = 0; i < swept.size(); ++i) {
    const size_t k = swept[i];
    for (int leg = 0; leg < 2; ++leg) {
      for (const SweptContact& s : contacts_[2 * i + leg]) {
        (*collides)[k] = 1;
        (*hit)[k] |= ChainsOf(s.contact);
      }
    }
  }
}

std::vector<PartialResult> PartialSearch::Find(const std::vector<PartialRequest>& requests) {
  const size_t n = requests.size();
  std::vector<PartialResult> results(n);
  std::vector<Try> tries;
  std::vector<char> collides;
  std::vector<ChainMask> hit;

  // The chains, all pairs a round at a time.
  hit_wanted_ = 1;
  std::vector<ChainMask> chains(n);
  std::vector<char> searching(n), free(n);
  std::vector<Cost> best(n);  // Of the free partial found, or the limit.
  for (size_t i = 0; i < n; ++i) best[i] = requests[i].limit;
  for (size_t i = 0; i < n; ++i) {
    chains[i] = ChainsOf(requests[i].first);
    searching[i] = chains[i] != 0;
  }
  for (int round = 0; round < kChainRounds; ++round) {
    tries.clear();
    for (size_t i = 0; i < n; ++i) {
      if (!searching[i]) continue;
      const PartialRequest& r = requests[i];
      const PartialRelease strongest{chains[i], 1, 0.5f, Stagger::kNone};
      tries.push_back(
          {static_cast<int>(i), ViaPose(r.hold->pose, *r.release, r.next->pose, strongest)});
    }
    if (tries.empty()) break;
    SweepTries(requests, tries, &collides, &hit);
    for (size_t k = 0; k < tries.size(); ++k) {
      const int i = tries[k].request;
      ++results[i].swept;
      if (!collides[k]) {
        free[i] = 1;
        searching[i] = 0;
        const PartialRequest& r = requests[i];
        const Phase& via = tries[k].via;
        const Cost cost = CostOf(r.hold->pose, via, r.next->pose);
        if (cost < r.limit) {
          results[i].found = true;
          results[i].partial = {chains[i], 1, 0.5f, Stagger::kNone};
          results[i].seconds = cost.seconds;
          best[i] = cost;
        }
      } else if ((hit[k] | chains[i]) == chains[i]) {
        searching[i] = 0;  // Nothing new to move: the release it is.
      } else {
        chains[i] |= hit[k];
      }
    }
  }

  // The options: each pair's candidates cheapest first, a few at a time
  // (only whether each is free matters now).
  hit_wanted_ = 0;
  struct Candidate {
    Cost cost;
    PartialRelease partial;
  };
  const size_t kept = static_cast<size_t>(kOptionRounds) * kOptionsPerRound;
  std::vector<std::vector<Candidate>> candidates(n);
  for (size_t i = 0; i < n; ++i) {
    if (!free[i]) continue;
    const PartialRequest& r = requests[i];
    for (ChainMask sub = chains[i]; sub != 0; sub = (sub - 1) & chains[i]) {
      for (const ViaOption& o : ViaOptions()) {
        Candidate c;
        c.partial = {sub, o.via, o.at, o.stagger};
        c.cost = CostOf(r.hold->pose, ViaPose(r.hold->pose, *r.release, r.next->pose, c.partial),
                        r.next->pose);
        if (c.cost < best[i]) candidates[i].push_back(c);
      }
    }
    // Only the cheapest few can be tried.
    std::vector<Candidate>& list = candidates[i];
    // A total order, so that ties fall the same way everywhere.
    const auto cheaper = [](const Candidate& a, const Candidate& b) {
      if (a.cost < b.cost) return true;
      if (b.cost < a.cost) return false;
      const PartialRelease &p = a.partial, &q = b.partial;
      return std::tie(p.chains, p.stagger, p.via, p.at) <
             std::tie(q.chains, q.stagger, q.via, q.at);
    };
    const size_t keep = std::min(kept, list.size());
    std::partial_sort(list.begin(), list.begin() + static_cast<long>(keep), list.end(), cheaper);
    list.resize(keep);
  }
  std::vector<size_t> cursor(n, 0);
  std::vector<char> improved(n, 0);
  for (int round = 0; round < kOptionRounds; ++round) {
    tries.clear();
    std::vector<const Candidate*> tried;
    for (size_t i = 0; i < n; ++i) {
      if (improved[i]) continue;
      const size_t end = std::min(candidates[i].size(), cursor[i] + kOptionsPerRound);
      for (size_t k = cursor[i]; k < end; ++k) {
        const PartialRequest& r = requests[i];
        tries.push_back({static_cast<int>(i), ViaPose(r.hold->pose, *r.release, r.next->pose,
                                                      candidates[i][k].partial)});
        tried.push_back(&candidates[i][k]);
      }
      cursor[i] = end;
    }
    if (tries.empty()) break;
    SweepTries(requests, tries, &collides, &hit);
    for (size_t k = 0; k < tries.size(); ++k) {
      const int i = tries[k].request;
      PartialResult& result = results[i];
      if (improved[i]) continue;  // A cheaper one of this round was free.
      ++result.swept;
      if (collides[k]) continue;
      improved[i] = 1;
      result.found = true;
      result.partial = tried[k]->partial;
      result.seconds = tried[k]->cost.seconds;
    }
  }
  return results;
}

}  // namespace dactyl::internal
