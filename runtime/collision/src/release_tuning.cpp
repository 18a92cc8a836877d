// SPDX-License-Identifier: MIT
#include "dactyl/collision/release_tuning.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dactyl/model/dof.h"
#include "transition_sweep.h"

namespace dactyl {
namespace {

// What a candidate release costs: a collision on the way in or in the pose
// itself outweighs everything; then each letter reached only through a
// collision, and its depth; then (a little) the distance from the author's
// release, so that the search changes no more than it must.
struct Cost {
  bool blocked = false;  // The pose or the way into it collides.
  int stuck = 0;
  float depth = 0;
  float change = 0;  // Degrees, summed over DOFs.
  double Total() const { return (blocked ? 1e6 : 0) + stuck * 100.0 + depth * 1e4 + change * 0.01; }
};

}  // namespace

ReleaseTuning TuneRelease(const Alphabet& alphabet, const HandModel& model, int letter,
                          int iterations, unsigned seed, float tolerance) {
  const CollisionModel collisions(model);
  TransitionSweeper sweeper(model, collisions);
  const Gesture& gesture = alphabet.letters[letter].gesture;
  const SweepEnd hold = sweeper.Prepare(gesture.Hold());
  std::vector<SweepEnd> firsts;
  for (const Letter& l : alphabet.letters) {
    if (l.loaded) firsts.push_back(sweeper.Prepare(l.gesture.phases.front()));
  }
  const Phase original = gesture.Release();
  std::vector<SweptContact> contacts;
  ReleaseTuning result;
  auto evaluate = [&](const Phase& release) {
    ++result.evaluations;
    Cost cost;
    const SweepEnd end = sweeper.Prepare(release);
    for (float g : end.separations) cost.blocked |= g < -tolerance;
    if (!cost.blocked) {
      sweeper.Sweep(hold, end, tolerance, &contacts);
      cost.blocked = !contacts.empty();
    }
    if (cost.blocked) return cost;
    for (const SweepEnd& first : firsts) {
      sweeper.Sweep(end, first, tolerance, &contacts);
      if (contacts.empty()) continue;
      ++cost.stuck;
      cost.depth += contacts.front().contact.depth;
    }
    for (int d = 0; d < kDofCount; ++d) cost.change += std::fabs(release[d] - original[d]);
    return cost;
  };

  Cost best_cost = evaluate(original);
  result.stuck_before = best_cost.stuck;
  result.depth_before = best_cost.depth;
  Phase best = original;
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0, 1);
  // The DOFs the search moves: the thumb's and the fingers' (the hand's
  // place and the wrist are the author's).
  std::uniform_int_distribution<int> dof(static_cast<int>(Dof::kThumb1x), kDofCount - 1);
  // Once every letter is free the search goes on, pulling the release back
  // toward the author's.
  for (int i = 0; i < iterations && (best_cost.stuck > 0 || best_cost.change > 0); ++i) {
    // Steps shrink from 20 degrees to 2 over the search.
    const float sigma = 20.f * std::pow(0.1f, static_cast<float>(i) / iterations);
    Phase candidate = best;
    const int moves = 1 + static_cast<int>(rng() % 3);
    for (int m = 0; m < moves; ++m) {
      const int d = dof(rng);
      const DofInfo& info = GetDofInfo(d);
      // Once every letter is free, half the steps go back toward the
      // author's value. Tenths of a degree, as the bundled files are written.
      const bool back = best_cost.stuck == 0 && rng() % 2 == 0;
      const float step = back ? (original[d] - candidate[d]) * 0.5f : normal(rng) * sigma;
      candidate[d] = std::round(std::clamp(candidate[d] + step, info.min, info.max) * 10) / 10;
    }
    const Cost cost = evaluate(candidate);
    if (cost.Total() < best_cost.Total()) {
      best_cost = cost;
      best = candidate;
    }
  }
  result.release = best;
  result.stuck_after = best_cost.blocked ? result.stuck_before : best_cost.stuck;
  result.depth_after = best_cost.depth;
  if (best_cost.blocked) result.release = original;
  return result;
}

}  // namespace dactyl
