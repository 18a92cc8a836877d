// SPDX-License-Identifier: MIT
// Collision benchmarks: the whole 26 x 26 release suggestion for the
// international alphabet, and the same pair tests done through FCL (the
// Flexible Collision Library, Debian's libfcl-dev, used here only), in one
// binary. Results and the command are in docs/benchmarks.md.
//
// "The same pair tests": one traced run of our sweeps records every
// (pose, capsule pair) it tested; the FCL run computes those poses' FK and
// asks FCL for the distance of exactly those pairs. Before timing, the two
// must agree on every tested separation to 1e-5 m.
//
// And what a user of FCL would write instead: FK and fcl::distance at
// uniform samples of every path the suggestion sweeps, as many a path as
// it takes to find every colliding path our sweep finds
// (BM_SuggestReleases_FclUniform).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

#include <fcl/narrowphase/distance.h>

#include "batch_kinematics.h"
#include "bench_data.h"
#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "random_poses.h"
#include "suggest_releases.h"
#include "transition_sweep.h"

namespace dactyl {
namespace {

const HandModel& Hand() { return testing::BenchHand(); }
const Alphabet& International() { return testing::BenchInternational(); }

const CollisionModel& Collisions() {
  static const CollisionModel collisions(Hand());
  return collisions;
}

// The suggestion's 1,378 paths: into each release, and for each ordered
// pair the direct path and the path out of the release.
struct Path {
  const Phase* from;
  const Phase* to;
};
std::vector<Path> SuggestionPaths() {
  std::vector<Path> paths;
  for (const Letter& a : International().letters) {
    paths.push_back({&a.gesture.Hold(), &a.gesture.Release()});
    for (const Letter& b : International().letters) {
      paths.push_back({&a.gesture.Hold(), &b.gesture.phases.front()});
      paths.push_back({&a.gesture.Release(), &b.gesture.phases.front()});
    }
  }
  return paths;
}

// Every pair test of every path, from one traced run of our sweeps.
struct TracedPath {
  Path path;
  std::vector<TransitionSweeper::PairTest> tests;
  std::vector<float> separations;  // Ours, for the agreement check.
};
const std::vector<TracedPath>& Traces() {
  static const std::vector<TracedPath> traces = [] {
    std::vector<TracedPath> out;
    TransitionSweeper sweeper(Hand(), Collisions());
    sweeper.set_first_contact_only(true);  // As SuggestReleases does.
    std::vector<SweptContact> contacts;
    PoseBatch one;
    one.Resize(1);
    CapsuleBatch capsules(Collisions());
    for (const Path& p : SuggestionPaths()) {
      TracedPath t{p, {}, {}};
      sweeper.set_trace(&t.tests);
      sweeper.Sweep(*p.from, *p.to, kDefaultCollisionTolerance, &contacts);
      for (const TransitionSweeper::PairTest& test : t.tests) {
        one.SetLerp(0, *p.from, *p.to, test.s);
        capsules.Compute(Hand(), one);
        const auto [a, b] = Collisions().pairs()[test.pair];
        t.separations.push_back(capsules.Separation(0, a, b));
      }
      out.push_back(std::move(t));
    }
    return out;
  }();
  return traces;
}

// FCL's view of our capsules: an fcl::Capsule (centred, along its z axis)
// and its pose in the capsule's node frame.
struct FclCapsule {
  fcl::Capsuled shape{0, 0};
  Transform local;  // Node frame <- capsule frame.
};
std::vector<FclCapsule> FclCapsules() {
  std::vector<FclCapsule> out;
  for (const CollisionCapsule& c : Collisions().capsules()) {
    const Vec3 axis = c.b - c.a;
    const float length = std::sqrt(Dot(axis, axis));
    const Vec3 z = axis * (1 / length);
    // Any x perpendicular to z.
    Vec3 x = std::fabs(z.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    x = x - z * Dot(x, z);
    x = x * (1 / std::sqrt(Dot(x, x)));
    const Vec3 y{z.y * x.z - z.z * x.y, z.z * x.x - z.x * x.z, z.x * x.y - z.y * x.x};
    out.push_back({fcl::Capsuled(c.radius, length), {x, y, z, (c.a + c.b) * 0.5f}});
  }
  return out;
}

fcl::Transform3d ToFcl(const Transform& t) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  const Vec3 cols[3] = {t.x, t.y, t.z};
  for (int c = 0; c < 3; ++c) {
    out.linear()(0, c) = cols[c].x;
    out.linear()(1, c) = cols[c].y;
    out.linear()(2, c) = cols[c].z;
  }
  out.translation() = fcl::Vector3d(t.t.x, t.t.y, t.t.z);
  return out;
}

// Replays the traced tests through FCL: FK once a pose (our FK), then
// fcl::distance for each tested pair. Returns the separations.
class FclReplay {
 public:
  FclReplay() : capsules_(FclCapsules()), nodes_(Hand().node_count()) {}

  void Run(const TracedPath& t, std::vector<double>* out) {
    out->clear();
    // FK once a pose, as our sweep does (its tests come level by level,
    // so one pose's tests are not all adjacent).
    poses_.clear();
    for (const TransitionSweeper::PairTest& test : t.tests) {
      auto [it, fresh] = poses_.try_emplace(test.s);
      if (fresh) {
        Phase pose;
        for (int d = 0; d < kDofCount; ++d) {
          pose[d] = (*t.path.from)[d] + ((*t.path.to)[d] - (*t.path.from)[d]) * test.s;
        }
        it->second.resize(Hand().node_count());
        ComputeForwardKinematics(Hand(), pose, it->second.data(), Hand().node_count());
      }
      const std::vector<Transform>& nodes = it->second;
      const auto [a, b] = Collisions().pairs()[test.pair];
      const fcl::Transform3d ta =
          ToFcl(nodes[Collisions().capsules()[a].node] * capsules_[a].local);
      const fcl::Transform3d tb =
          ToFcl(nodes[Collisions().capsules()[b].node] * capsules_[b].local);
      fcl::DistanceRequestd request;
      request.gjk_solver_type = fcl::GST_INDEP;
      fcl::DistanceResultd result;
      out->push_back(
          fcl::distance(&capsules_[a].shape, ta, &capsules_[b].shape, tb, request, result));
    }
  }

 private:
  std::vector<FclCapsule> capsules_;
  std::vector<Transform> nodes_;
  std::unordered_map<float, std::vector<Transform>> poses_;
};

long long TestCount() {
  long long n = 0;
  for (const TracedPath& t : Traces()) n += static_cast<long long>(t.tests.size());
  return n;
}

// FCL gives 0 (or a negative depth) for overlapping capsules; above zero
// both must give the same distance.
bool Agree(double fcl, float ours) {
  if (ours <= 0) return fcl <= 1e-5;
  return std::fabs(fcl - ours) <= 1e-5;
}

void BM_SuggestReleases_Dactyl(benchmark::State& state) {
  size_t stuck = 0;
  for (auto _ : state) {
    const std::vector<ReleaseSuggestion> s = SuggestReleases(International(), Hand());
    stuck = 0;
    for (const ReleaseSuggestion& r : s) stuck += r.release_collides;
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["pair_tests"] = static_cast<double>(TestCount());
  state.counters["stuck"] = static_cast<double>(stuck);
  state.SetItemsProcessed(state.iterations() * TestCount());
}
BENCHMARK(BM_SuggestReleases_Dactyl)->Unit(benchmark::kMillisecond);

// The same without the partial search: direct or the whole release only.
void BM_SuggestReleases_NoPartial(benchmark::State& state) {
  for (auto _ : state) {
    const std::vector<ReleaseSuggestion> s =
        SuggestReleases(International(), Hand(), kDefaultCollisionTolerance, {}, false);
    benchmark::DoNotOptimize(s.data());
  }
}
BENCHMARK(BM_SuggestReleases_NoPartial)->Unit(benchmark::kMillisecond);

void BM_SuggestReleases_FclPairTests(benchmark::State& state) {
  FclReplay replay;
  std::vector<double> distances;
  for (const TracedPath& t : Traces()) {
    replay.Run(t, &distances);
    for (size_t i = 0; i < distances.size(); ++i) {
      if (!Agree(distances[i], t.separations[i])) {
        char message[300];
        const auto [a, b] = Collisions().pairs()[t.tests[i].pair];
        std::snprintf(message, sizeof message,
                      "FCL and dactyl disagree: %.7f vs %.7f m (%s / %s at %g)", distances[i],
                      t.separations[i], Collisions().capsules()[a].name.c_str(),
                      Collisions().capsules()[b].name.c_str(), t.tests[i].s);
        state.SkipWithError(message);
        return;
      }
    }
  }
  for (auto _ : state) {
    for (const TracedPath& t : Traces()) {
      replay.Run(t, &distances);
      benchmark::DoNotOptimize(distances.data());
    }
  }
  state.counters["pair_tests"] = static_cast<double>(TestCount());
  state.SetItemsProcessed(state.iterations() * TestCount());
}
BENCHMARK(BM_SuggestReleases_FclPairTests)->Unit(benchmark::kMillisecond);

// What a user of FCL would write for the suggestion instead of our sweep:
// FK at n + 1 uniform samples of each path (its ends included) and
// fcl::distance on every checked pair, the capsules shrunk by half the
// tolerance each (so that an overlap is a penetration deeper than it),
// stopping at the first sample that collides. (fcl::collide on capsules
// reports overlaps of a few tenths of a millimetre where there are none:
// its distance is the exact one.)
class FclUniform {
 public:
  FclUniform() : nodes_(Hand().node_count()) {
    for (FclCapsule c : FclCapsules()) {
      c.shape.radius -= kDefaultCollisionTolerance / 2;
      capsules_.push_back(c);
    }
  }
  bool Collides(const Phase& a, const Phase& b, int n) {
    std::vector<fcl::Transform3d> world(capsules_.size());
    for (int k = 0; k <= n; ++k) {
      Phase pose;
      for (int d = 0; d < kDofCount; ++d) pose[d] = a[d] + (b[d] - a[d]) * k / n;
      ComputeForwardKinematics(Hand(), pose, nodes_.data(), Hand().node_count());
      for (size_t c = 0; c < capsules_.size(); ++c) {
        world[c] = ToFcl(nodes_[Collisions().capsules()[c].node] * capsules_[c].local);
      }
      for (const auto& [i, j] : Collisions().pairs()) {
        fcl::DistanceRequestd request;
        request.gjk_solver_type = fcl::GST_INDEP;
        fcl::DistanceResultd result;
        if (fcl::distance(&capsules_[i].shape, world[i], &capsules_[j].shape, world[j], request,
                          result) <= 0) {
          return true;
        }
      }
    }
    return false;
  }

 private:
  std::vector<FclCapsule> capsules_;
  std::vector<Transform> nodes_;
};

// Every path the suggestion sweeps: the direct and release paths of every
// pair, and the partial search's candidates (each leg through each via).
struct OwnedPath {
  Phase from, to;
};
const std::vector<OwnedPath>& SweptPaths() {
  static const std::vector<OwnedPath> paths = [] {
    std::vector<std::pair<Phase, Phase>> traced;
    internal::SuggestReleasesTraced(International(), Hand(), kDefaultCollisionTolerance, {}, true,
                                    &traced);
    std::vector<OwnedPath> out;
    for (const auto& [from, to] : traced) out.push_back({from, to});
    return out;
  }();
  return paths;
}

// The fewest uniform samples a path with which FCL finds every path our
// sweep finds colliding (0 when some stay unfound up to `most`), and how
// many those are.
std::pair<int, int> UniformSamplesNeeded(int most) {
  TransitionSweeper sweeper(Hand(), Collisions());
  sweeper.set_first_contact_only(true);
  std::vector<SweptContact> contacts;
  std::vector<const OwnedPath*> colliding;
  for (const OwnedPath& p : SweptPaths()) {
    sweeper.Sweep(p.from, p.to, kDefaultCollisionTolerance, &contacts);
    if (!contacts.empty()) colliding.push_back(&p);
  }
  FclUniform fcl;
  for (int n = 1; n <= most; ++n) {
    bool all = true;
    for (const OwnedPath* p : colliding) {
      if (!fcl.Collides(p->from, p->to, n)) {
        all = false;
        break;
      }
    }
    if (all) return {n, static_cast<int>(colliding.size())};
  }
  return {0, static_cast<int>(colliding.size())};
}

void BM_SuggestReleases_FclUniform(benchmark::State& state) {
  static const std::pair<int, int> needed = UniformSamplesNeeded(2000);
  const auto [n, colliding] = needed;
  if (n == 0) {
    state.SkipWithError("FCL's uniform samples missed a colliding path even at 2000 a path");
    return;
  }
  FclUniform fcl;
  int found = 0;
  for (auto _ : state) {
    found = 0;
    for (const OwnedPath& p : SweptPaths()) found += fcl.Collides(p.from, p.to, n);
  }
  state.counters["samples_a_path"] = n;
  state.counters["paths"] = static_cast<double>(SweptPaths().size());
  state.counters["colliding"] = colliding;
  state.counters["found"] = found;
}
BENCHMARK(BM_SuggestReleases_FclUniform)->Unit(benchmark::kMillisecond)->Iterations(1);

// One capsule pair test: SIMD across 64 poses against FCL's one at a time.
void BM_PairTest_Dactyl(benchmark::State& state) {
  const PoseBatch poses = testing::BatchAlong(International().letters[0].gesture.Hold(),
                                              International().letters[1].gesture.Hold(), 64);
  CapsuleBatch capsules(Collisions());
  capsules.Compute(Hand(), poses);
  std::vector<float> separations(static_cast<size_t>(Collisions().pair_count()) *
                                 capsules.stride());
  for (auto _ : state) {
    capsules.PairSeparations(separations.data());
    benchmark::DoNotOptimize(separations.data());
  }
  state.SetItemsProcessed(state.iterations() * Collisions().pair_count() * 64);
}
BENCHMARK(BM_PairTest_Dactyl);

void BM_PairTest_Fcl(benchmark::State& state) {
  const std::vector<FclCapsule> capsules = FclCapsules();
  std::vector<Transform> nodes(Hand().node_count());
  ComputeForwardKinematics(Hand(), International().letters[0].gesture.Hold(), nodes.data(),
                           Hand().node_count());
  std::vector<fcl::Transform3d> world;
  for (size_t c = 0; c < capsules.size(); ++c) {
    world.push_back(ToFcl(nodes[Collisions().capsules()[c].node] * capsules[c].local));
  }
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  for (auto _ : state) {
    for (const auto& [a, b] : Collisions().pairs()) {
      fcl::DistanceResultd result;
      benchmark::DoNotOptimize(fcl::distance(&capsules[a].shape, world[a], &capsules[b].shape,
                                             world[b], request, result));
    }
  }
  state.SetItemsProcessed(state.iterations() * Collisions().pair_count());
}
BENCHMARK(BM_PairTest_Fcl);

// Capsules (FK included) of 64 poses at once.
void BM_Capsules_Batch(benchmark::State& state) {
  const PoseBatch poses = testing::BatchAlong(International().letters[0].gesture.Hold(),
                                              International().letters[1].gesture.Hold(), 64);
  CapsuleBatch capsules(Collisions());
  for (auto _ : state) {
    capsules.Compute(Hand(), poses);
    benchmark::DoNotOptimize(&capsules);
  }
  state.SetItemsProcessed(state.iterations() * 64);
}
BENCHMARK(BM_Capsules_Batch);

}  // namespace
}  // namespace dactyl

BENCHMARK_MAIN();
