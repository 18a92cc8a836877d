// SPDX-License-Identifier: MIT
// Renderer benchmarks on the headless context (Mesa llvmpipe here: no GPU).
// BM_DrawHand_Cpu times the CPU work of HandRenderer::Draw on the calling
// thread (uniforms, draw calls); BM_DrawHand_Frame a whole frame, finished
// and read back. BM_DrawSkin_* do the same for the segments (0), the rigid
// skin of the bundled segments, skinned on the GPU (1), and a skin of about
// 40k triangles (2: that one subdivided), the size of a generated skin.
// Results in docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"

namespace dactyl::gl {
namespace {

enum class Drawn { kSegments, kRigidSkin, kDenseSkin };

// `skin` with its first triangles split in four (edge midpoints shared,
// weights and normals interpolated) until it has about `triangles`.
Skin Subdivided(const Skin& skin, int triangles) {
  Skin out = skin;
  out.mesh.indices.clear();
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
  const auto midpoint = [&](uint32_t a, uint32_t b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    const uint32_t m = static_cast<uint32_t>(out.mesh.positions.size());
    out.mesh.positions.push_back((out.mesh.positions[a] + out.mesh.positions[b]) * 0.5f);
    Vec3 n = out.mesh.normals[a] + out.mesh.normals[b];
    out.mesh.normals.push_back(n * (1 / std::sqrt(Dot(n, n))));
    out.joint_indices.push_back(out.joint_indices[a]);
    std::array<float, kMaxSkinInfluences> w = out.weights[a];
    for (float& x : w) x *= 0.5f;
    for (int k = 0; k < kMaxSkinInfluences; ++k) w[k] += 0.5f * out.weights[b][k];
    out.weights.push_back(w);  // Same joints at both ends in a rigid skin.
    midpoints[key] = m;
    return m;
  };
  const int count = skin.mesh.triangle_count();
  int made = count;
  for (int t = 0; t < count; ++t) {
    const uint32_t a = skin.mesh.indices[3 * t], b = skin.mesh.indices[3 * t + 1],
                   c = skin.mesh.indices[3 * t + 2];
    if (made >= triangles) {
      out.mesh.indices.insert(out.mesh.indices.end(), {a, b, c});
      continue;
    }
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.mesh.indices.insert(out.mesh.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    made += 3;
  }
  return out;
}

struct Scene {
  std::unique_ptr<HeadlessContext> context;
  HandModel model;
  OffscreenTarget target;
  std::unique_ptr<HandRenderer> renderer;
  std::vector<Transform> nodes;
  Camera camera;

  // tiny: one triangle a segment, so that the timing holds only our work
  // and the driver's per-call cost, not llvmpipe's software vertex shading.
  bool Init(int size, std::string* error, bool tiny = false, Drawn drawn = Drawn::kSegments) {
    Result<std::unique_ptr<HeadlessContext>> made = HeadlessContext::Create();
    if (!made.ok()) {
      *error = made.problems.ToString();
      return false;
    }
    context = std::move(*made.value);
    const std::string path = std::string(DACTYL_SOURCE_DIR) + "/assets/hand/hand.json";
    model = *LoadHandModel(path).value;
    Result<std::vector<Mesh>> meshes = LoadHandMeshes(model, path);
    if (!meshes.ok() || target.Create(size, size, 8).HasErrors()) return false;
    if (tiny) {
      for (Mesh& m : *meshes.value) {
        m.positions.resize(3);
        m.normals.resize(3);
        m.indices = {0, 1, 2};
      }
    }
    renderer = std::make_unique<HandRenderer>();
    std::vector<Transform> rest(model.node_count());
    ComputeForwardKinematics(model, Phase{}, rest.data(), model.node_count());
    Skin skin = SkinFromSegments(model, *meshes.value, rest.data());
    if (drawn == Drawn::kDenseSkin) skin = Subdivided(skin, 40000);
    const Problems problems =
        renderer->Init(model, *meshes.value, drawn == Drawn::kSegments ? nullptr : &skin);
    if (problems.HasErrors()) {
      *error = problems.ToString();
      return false;
    }
    nodes.resize(model.node_count());
    Phase pose;
    pose[Dof::kIndex1x] = 40;
    ComputeForwardKinematics(model, pose, nodes.data(), model.node_count());
    return true;
  }
};

// Argument 1: one triangle a segment (17 draw calls, our CPU work alone).
void BM_DrawHand_Cpu(benchmark::State& state) {
  Scene scene;
  std::string error;
  if (!scene.Init(480, &error, state.range(0) == 1)) {
    state.SkipWithError(error.c_str());
    return;
  }
  scene.target.Bind();
  int n = 0;
  for (auto _ : state) {
    scene.renderer->Draw(scene.nodes.data(), scene.camera, 480, 480, {});
    if (++n % 64 == 0) {
      state.PauseTiming();
      glFinish();  // Keep the driver's queue short, outside the timing.
      state.ResumeTiming();
    }
  }
  state.counters["triangles"] = scene.renderer->triangle_count();
}
BENCHMARK(BM_DrawHand_Cpu)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_DrawHand_Frame(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  Scene scene;
  std::string error;
  if (!scene.Init(size, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  Image image;
  for (auto _ : state) {
    scene.target.Bind();
    scene.renderer->Draw(scene.nodes.data(), scene.camera, size, size, {});
    scene.target.Read(&image);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DrawHand_Frame)->Arg(240)->Arg(480)->Unit(benchmark::kMillisecond)->UseRealTime();

// Argument: what is drawn (Drawn: segments, rigid skin, ~40k-triangle skin).
void BM_DrawSkin_Cpu(benchmark::State& state) {
  Scene scene;
  std::string error;
  if (!scene.Init(480, &error, false, static_cast<Drawn>(state.range(0)))) {
    state.SkipWithError(error.c_str());
    return;
  }
  scene.target.Bind();
  int n = 0;
  for (auto _ : state) {
    scene.renderer->Draw(scene.nodes.data(), scene.camera, 480, 480, {});
    if (++n % 64 == 0) {
      state.PauseTiming();
      glFinish();
      state.ResumeTiming();
    }
  }
  state.counters["triangles"] = scene.renderer->triangle_count();
}
BENCHMARK(BM_DrawSkin_Cpu)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

// A whole 480x480 frame, finished and read back (wall time).
void BM_DrawSkin_Frame(benchmark::State& state) {
  Scene scene;
  std::string error;
  if (!scene.Init(480, &error, false, static_cast<Drawn>(state.range(0)))) {
    state.SkipWithError(error.c_str());
    return;
  }
  Image image;
  for (auto _ : state) {
    scene.target.Bind();
    scene.renderer->Draw(scene.nodes.data(), scene.camera, 480, 480, {});
    scene.target.Read(&image);
  }
  state.counters["triangles"] = scene.renderer->triangle_count();
}
BENCHMARK(BM_DrawSkin_Frame)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dactyl::gl

BENCHMARK_MAIN();
