// SPDX-License-Identifier: MIT
#include "dactyl/collision/alphabet_collisions.h"

#include <cstdio>
#include <limits>

#include "dactyl/io/file_util.h"
#include "dactyl/model/forward_kinematics.h"
#include "partial_search.h"
#include "suggest_releases.h"
#include "transition_sweep.h"

namespace dactyl {

std::string DescribeContact(const CollisionModel& collisions, const Contact& c) {
  char depth[32];
  std::snprintf(depth, sizeof depth, "%.1f mm", c.depth * 1000);
  return collisions.capsules()[c.capsule_a].name + " / " + collisions.capsules()[c.capsule_b].name +
         " " + depth;
}

std::string DescribePathContact(const CollisionModel& collisions, const SweptContact& c,
                                bool through_release) {
  char where[64];
  if (!through_release) {
    std::snprintf(where, sizeof where, "%.0f %% of the way", 100.0 * c.time);
  } else if (c.time < 1) {
    std::snprintf(where, sizeof where, "%.0f %% of the way into the release", 100.0 * c.time);
  } else {
    std::snprintf(where, sizeof where, "%.0f %% of the way out of the release",
                  100.0 * (c.time - 1));
  }
  return DescribeContact(collisions, c.contact) + ", " + where;
}

std::string DescribeReleaseCollision(const Alphabet& alphabet, const CollisionModel& collisions,
                                     const ReleaseSuggestion& s) {
  return alphabet.letters[s.from].name + " -> " + alphabet.letters[s.to].name +
         " collides even through the release: " +
         DescribePathContact(collisions, s.release_worst, true);
}

namespace {

// "hold phase", "release phase", "phase 2".
std::string PhaseName(const Gesture& g, int phase) {
  if (phase == g.HoldIndex()) return "hold phase";
  if (phase == g.ReleaseIndex()) return "release phase";
  return "phase " + std::to_string(phase + 1);
}

Problems CheckPhases(const Alphabet& alphabet, const HandModel& model, const std::string& dir,
                     float tolerance, bool holds_only, const ProgressHook& progress) {
  Problems problems;
  const CollisionModel collisions(model);
  TransitionSweeper sweeper(model, collisions);
  std::vector<Transform> nodes(model.node_count());
  std::vector<Contact> contacts;
  std::vector<SweptContact> swept;
  const int64_t total = static_cast<int64_t>(alphabet.letters.size());
  for (int64_t done = 0; done < total; ++done) {
    if (!ReportProgress(progress, done, total)) return problems;
    const Letter& letter = alphabet.letters[done];
    if (!letter.loaded) continue;
    const Gesture& g = letter.gesture;
    const std::string file = JoinPath(dir, letter.file);
    bool previous_free = false;
    for (int p = 0; p < static_cast<int>(g.phases.size()); ++p) {
      if (holds_only && p != g.HoldIndex()) continue;
      ComputeForwardKinematics(model, g.phases[p], nodes.data(), model.node_count());
      collisions.Check(nodes.data(), tolerance, &contacts);
      for (const Contact& c : contacts) {
        problems.AddWarning(
            file, 0,
            PhaseName(g, p) + ": parts pass through each other: " + DescribeContact(collisions, c));
      }
      // The way from the previous phase, played on every spelling of the
      // letter (reported only when both of its ends are free).
      const bool ends_free = previous_free && contacts.empty();
      previous_free = contacts.empty();
      if (holds_only || !ends_free) continue;
      sweeper.Sweep(g.phases[p - 1], g.phases[p], tolerance, &swept);
      if (swept.empty()) continue;
      problems.AddWarning(file, 0,
                          PhaseName(g, p - 1) + " -> " + PhaseName(g, p) +
                              ": parts pass through each other on the way: " +
                              DescribePathContact(collisions, swept.front(), false));
    }
  }
  ReportProgress(progress, total, total);
  return problems;
}

}  // namespace

Problems CheckHoldCollisions(const Alphabet& alphabet, const HandModel& model,
                             const std::string& dir, float tolerance) {
  return CheckPhases(alphabet, model, dir, tolerance, true, {});
}

Problems CheckPhaseCollisions(const Alphabet& alphabet, const HandModel& model,
                              const std::string& dir, float tolerance,
                              const ProgressHook& progress) {
  return CheckPhases(alphabet, model, dir, tolerance, false, progress);
}

std::vector<ReleaseSuggestion> SuggestReleases(const Alphabet& alphabet, const HandModel& model,
                                               float tolerance, const ProgressHook& progress,
                                               bool search_partial) {
  return internal::SuggestReleasesTraced(alphabet, model, tolerance, progress, search_partial,
                                         nullptr);
}

std::vector<ReleaseSuggestion> internal::SuggestReleasesTraced(
    const Alphabet& alphabet, const HandModel& model, float tolerance, const ProgressHook& progress,
    bool search_partial, std::vector<std::pair<Phase, Phase>>* traced) {
  const CollisionModel collisions(model);
  TransitionSweeper sweeper(model, collisions);
  sweeper.set_path_trace(traced);
  sweeper.set_first_contact_only(true);  // Whether, not how deep.
  const int n = static_cast<int>(alphabet.letters.size());
  // Each letter's hold, release and first phase, prepared once, together.
  std::vector<Phase> poses;
  for (const Letter& letter : alphabet.letters) {
    if (!letter.loaded) continue;
    poses.insert(poses.end(),
                 {letter.gesture.Hold(), letter.gesture.Release(), letter.gesture.phases.front()});
  }
  const size_t loaded = poses.size() / 3;
  const int64_t total = static_cast<int64_t>(loaded * (2 * loaded + 1));  // The paths.
  if (!ReportProgress(progress, 0, total)) return {};
  const std::vector<SweepEnd> prepared = sweeper.Prepare(poses);
  struct Ends {
    const SweepEnd *hold, *release, *first;
  };
  std::vector<Ends> ends(n);
  for (int a = 0, k = 0; a < n; ++a) {
    if (!alphabet.letters[a].loaded) continue;
    ends[a] = {&prepared[k], &prepared[k + 1], &prepared[k + 2]};
    k += 3;
  }
  // The speller's paths, swept together: hold(from) -> first(to) when the
  // release is skipped, hold(from) -> release(from) -> first(to) when it
  // is played; the way into each release is the same whatever follows.
  std::vector<TransitionSweeper::Path> paths;
  std::vector<size_t> into_release(n);  // Each letter's path into its release.
  std::vector<ReleaseSuggestion> out;
  std::vector<size_t> direct_path;  // Per suggestion; its path out of the
                                    // release follows it.
  paths.reserve(static_cast<size_t>(total));
  out.reserve(loaded * loaded);
  direct_path.reserve(loaded * loaded);
  for (int a = 0; a < n; ++a) {
    if (!alphabet.letters[a].loaded) continue;
    // A thousand letters take a third of a second to lay out: a stop is
    // heard on the way.
    if (!ReportProgress(progress, 0, total)) return {};
    into_release[a] = paths.size();
    paths.push_back({ends[a].hold, ends[a].release});
    for (int b = 0; b < n; ++b) {
      if (!alphabet.letters[b].loaded) continue;
      ReleaseSuggestion s;
      s.from = a;
      s.to = b;
      out.push_back(s);
      direct_path.push_back(paths.size());
      paths.push_back({ends[a].hold, ends[b].first});
      paths.push_back({ends[a].release, ends[b].first});
    }
  }
  std::vector<std::vector<SweptContact>> contacts;
  if (!sweeper.SweepMany(paths, tolerance, &contacts, progress)) return {};
  for (size_t i = 0; i < out.size(); ++i) {
    ReleaseSuggestion& s = out[i];
    const std::vector<SweptContact>& direct = contacts[direct_path[i]];
    const std::vector<SweptContact>& out_of_release = contacts[direct_path[i] + 1];
    const std::vector<SweptContact>& into = contacts[into_release[s.from]];
    s.direct_collides = !direct.empty();
    if (!direct.empty()) s.direct_worst = direct.front();
    s.release_collides = !out_of_release.empty() || !into.empty();
    if (!out_of_release.empty()) {
      s.release_worst = out_of_release.front();
      s.release_worst.time += 1;  // On the second stretch.
    }
    if (!into.empty() && into.front().contact.depth > s.release_worst.contact.depth) {
      s.release_worst = into.front();
    }
  }
  internal::PartialSearch search(model, collisions, &sweeper, alphabet.timing, tolerance);
  std::vector<internal::PartialRequest> requests;
  std::vector<size_t> requested;  // Index into `out` of each request.
  for (size_t i = 0; i < out.size(); ++i) {
    ReleaseSuggestion& s = out[i];
    const Ends& from = ends[s.from];
    const Ends& to = ends[s.to];
    s.direct_seconds = search.Seconds(from.hold->pose, to.first->pose);
    s.release_seconds = search.Seconds(from.hold->pose, from.release->pose) +
                        search.Seconds(from.release->pose, to.first->pose);
    if (!search_partial || !s.direct_collides) continue;
    // Cheaper than the whole release; anything free, when that collides.
    const internal::Cost limit =
        s.release_collides
            ? internal::Cost{std::numeric_limits<float>::infinity(), 0}
            : internal::Cost{s.release_seconds,
                             search.Motion(from.hold->pose, from.release->pose, to.first->pose)};
    requests.push_back({from.hold, &from.release->pose, to.first, s.direct_worst.contact, limit});
    requested.push_back(i);
  }
  const std::vector<internal::PartialResult> found = search.Find(requests);
  for (size_t k = 0; k < found.size(); ++k) {
    ReleaseSuggestion& s = out[requested[k]];
    s.partial_candidates = found[k].swept;
    s.partial_found = found[k].found;
    if (found[k].found) {
      s.partial = found[k].partial;
      s.partial_seconds = found[k].seconds;
    }
  }
  if (!ReportProgress(progress, total, total)) return {};
  return out;
}

}  // namespace dactyl
