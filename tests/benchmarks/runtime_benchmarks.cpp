// SPDX-License-Identifier: MIT
// Runtime benchmarks: sampling + FK against the naive implementation,
// spelling a long text, loading an alphabet. Results and the command that
// reproduces them are in docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <random>
#include <string>
#include <vector>

#include "batch_kinematics.h"
#include "bench_data.h"
#include "dactyl/export/gltf_export.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/inverse_kinematics.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "naive_forward_kinematics.h"
#include "random_poses.h"

namespace dactyl {
namespace {

using testing::SourceFile;
const HandModel& Hand() { return testing::BenchHand(); }
const Alphabet& Fixture() { return testing::BenchFixture(); }

// A text of `letters` letters from the fixture, in words of 3 to 8.
std::string Text(int letters) {
  std::mt19937 rng(1);
  const char* pool = "ABCEHJLO";
  std::string text;
  int in_word = 0, word = 5;
  for (int i = 0; i < letters; ++i) {
    text += pool[rng() % 8];
    if (++in_word == word) {
      text += rng() % 6 == 0 ? ". " : " ";
      in_word = 0;
      word = 3 + static_cast<int>(rng() % 6);
    }
  }
  return text;
}

const Timeline& SpelledTimeline() {
  static const Timeline timeline = Spell(Text(300), Fixture()).timeline;
  return timeline;
}

constexpr float kFrame = 1.f / 240;

// The obvious way: binary search for every sample, glm::rotate per axis and
// full 4x4 products.
void BM_SampleFk_Naive(benchmark::State& state) {
  const Timeline& timeline = SpelledTimeline();
  std::vector<glm::mat4> out;
  Phase pose;
  float t = 0;
  for (auto _ : state) {
    SampleTimeline(timeline, t, &pose);
    testing::NaiveForwardKinematics(Hand(), pose, &out);
    benchmark::DoNotOptimize(out.data());
    t += kFrame;
    if (t > timeline.Duration()) t = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleFk_Naive);

// Parsing a manifest of N letters: linear since JsonLines finds every key's
// lines in one pass (it rescanned the text for each letter).
void BM_ParseManifest(benchmark::State& state) {
  std::string json =
      "{\"format\": \"dactyl-alphabet\", \"version\": 1, \"name\": \"x\",\n"
      "\"letters\": [\n";
  for (int i = 0; i < state.range(0); ++i) {
    json += std::string(i ? "," : "") + "{\"letter\": \"L" + std::to_string(i) + "\"}\n";
  }
  json += "]}\n";
  for (auto _ : state) {
    const dactyl::Result<dactyl::Alphabet> r = dactyl::ParseManifest(json, "m.json");
    benchmark::DoNotOptimize(r.value->letters.size());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ParseManifest)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// dactyl: the cursor sampler and the FK job into a caller-owned buffer.
// Argument 1 forces the baseline x86-64 kernel.
void BM_SampleFk_Dactyl(benchmark::State& state) {
  const Timeline& timeline = SpelledTimeline();
  TimelineSampler sampler(timeline);
  std::vector<Transform> out(Hand().node_count());
  Phase pose;
  ForwardKinematicsJob job;
  job.model = &Hand();
  job.phase = &pose;
  job.output = out.data();
  job.output_size = static_cast<int>(out.size());
  job.portable = state.range(0) == 1;
  state.SetLabel(job.portable || !ForwardKinematicsUsesAvx2() ? "portable" : "avx2");
  float t = 0;
  for (auto _ : state) {
    sampler.Sample(t, &pose);
    job.Run();
    benchmark::DoNotOptimize(out.data());
    t += kFrame;
    if (t > timeline.Duration()) t = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleFk_Dactyl)->Arg(0)->Arg(1);

std::vector<Phase> RandomPoses(int n) { return testing::RandomPoses(n, 2); }

void BM_Fk_Naive(benchmark::State& state) {
  const std::vector<Phase> poses = RandomPoses(1024);
  std::vector<glm::mat4> out;
  size_t i = 0;
  for (auto _ : state) {
    testing::NaiveForwardKinematics(Hand(), poses[i++ & 1023], &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Fk_Naive);

// One step of the viewport's drag: the index fingertip following the mouse
// (the editor solves once a frame, from the last frame's pose), the target
// moving 2 mm a step along a circle the finger can reach.
void BM_IkDragStep(benchmark::State& state) {
  const HandModel& model = testing::BenchHand();
  const int node = model.FindNode("index_3");
  const std::vector<int> dofs = IkDofs(model, node, false);
  const Vec3 tip{0, model.nodes()[node].length, 0};
  Phase pose;
  pose[Dof::kIndex1x] = 40;
  std::vector<Transform> nodes(model.node_count());
  ComputeForwardKinematics(model, pose, nodes.data(), model.node_count());
  const Vec3 centre = nodes[node].Apply(tip) + Vec3{0, -0.01f, 0.01f};
  int step = 0;
  for (auto _ : state) {
    const float a = 0.08f * static_cast<float>(step++ % 78);  // 2 mm at a radius of 25 mm.
    const Vec3 target = centre + Vec3{0.025f * std::sin(a), 0, 0.025f * std::cos(a) - 0.025f};
    benchmark::DoNotOptimize(SolveIk(model, {node, tip, target}, dofs, &pose));
  }
}
BENCHMARK(BM_IkDragStep);

void BM_Fk_Dactyl(benchmark::State& state) {
  const std::vector<Phase> poses = RandomPoses(1024);
  std::vector<Transform> out(Hand().node_count());
  ForwardKinematicsJob job;
  job.model = &Hand();
  job.output = out.data();
  job.output_size = static_cast<int>(out.size());
  job.portable = state.range(0) == 1;
  size_t i = 0;
  for (auto _ : state) {
    job.phase = &poses[i++ & 1023];
    job.Run();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Fk_Dactyl)->Arg(0)->Arg(1);

// FK of random poses at once, eight poses a vector (SIMD across poses):
// Args(portable, poses); portable 1 is the baseline x86-64 kernel. Items
// are poses. 64 poses' transforms (52 KB) stay in the cache, as the single
// pose FK's do; 1,024 poses' (835 KB) go out to memory.
void BM_Fk_Batch(benchmark::State& state) {
  const std::vector<Phase> poses = RandomPoses(static_cast<int>(state.range(1)));
  const PoseBatch batch = testing::BatchOf(poses);
  TransformBatch out;
  const bool portable = state.range(0) == 1;
  for (auto _ : state) {
    ComputeForwardKinematicsBatch(Hand(), batch, &out, portable);
    benchmark::DoNotOptimize(&out);
  }
  state.SetItemsProcessed(state.iterations() * batch.size());
}
BENCHMARK(BM_Fk_Batch)->Args({0, 64})->Args({1, 64})->Args({0, 1024});

void BM_Spell10000Letters(benchmark::State& state) {
  const std::string text = Text(10000);
  for (auto _ : state) {
    SpellResult r = Spell(text, Fixture());
    benchmark::DoNotOptimize(r.timeline.keys.data());
  }
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_Spell10000Letters)->Unit(benchmark::kMillisecond);

// dactyl export's work for a 1,000-letter text (the international alphabet,
// words of 3 to 8 letters): spelling, sampling at 60 Hz, FK, the glTF JSON
// and buffer, and writing the .glb.
void BM_ExportGltf1000Letters(benchmark::State& state) {
  const Alphabet& international = testing::BenchInternational();
  static const std::vector<Mesh> meshes =
      *LoadHandMeshes(Hand(), SourceFile("assets/hand/hand.json")).value;
  std::mt19937 rng(3);
  std::string text;
  for (int letters = 0; letters < 1000;) {
    const int word = 3 + static_cast<int>(rng() % 6);
    for (int i = 0; i < word && letters < 1000; ++i, ++letters) text += char('A' + rng() % 26);
    text += ' ';
  }
  char pattern[] = "/tmp/dactyl-bench-XXXXXX";
  const std::string dir = mkdtemp(pattern);
  size_t bytes = 0;
  for (auto _ : state) {
    const Timeline timeline = Spell(text, international).timeline;
    const GltfAsset asset = BuildGltf(Hand(), meshes, timeline, text);
    WriteGltf(dir + "/export.glb", asset);
    bytes = asset.json.size() + asset.bin.size();
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  std::system(("rm -rf '" + dir + "'").c_str());
}
BENCHMARK(BM_ExportGltf1000Letters)->Unit(benchmark::kMillisecond);

// An alphabet of 26 letters (A..Z, each a fixture gesture) written to a
// temporary folder, loaded from disk each iteration.
void BM_LoadAlphabet26(benchmark::State& state) {
  char pattern[] = "/tmp/dactyl-bench-XXXXXX";
  const std::string dir = mkdtemp(pattern);
  Alphabet a = Fixture();
  const std::vector<Letter> fixture_letters = a.letters;
  a.letters.clear();
  for (char c = 'A'; c <= 'Z'; ++c) {
    Letter l = fixture_letters[(c - 'A') % fixture_letters.size()];
    l.name = std::string(1, c);
    l.file = l.name + ".xml";
    l.gesture.phases[0][Dof::kWristX] = static_cast<float>(c - 'A');
    a.letters.push_back(l);
  }
  SaveAlphabet(dir, a);
  for (auto _ : state) {
    Result<Alphabet> r = LoadAlphabet(dir);
    if (!r.ok()) state.SkipWithError(r.problems.ToString().c_str());
    benchmark::DoNotOptimize(r.value->letters.data());
  }
  std::system(("rm -rf '" + dir + "'").c_str());
}
BENCHMARK(BM_LoadAlphabet26)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dactyl

BENCHMARK_MAIN();
