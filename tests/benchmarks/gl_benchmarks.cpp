// SPDX-License-Identifier: MIT
// Renderer benchmarks on the headless context (Mesa llvmpipe here: no GPU).
// BM_DrawHand_Cpu times the CPU work of HandRenderer::Draw on the calling
// thread (uniforms, draw calls); BM_DrawHand_Frame a whole frame, finished
// and read back. BM_DrawSkin_* do the same for the segments (0), the rigid
// skin of the bundled segments, skinned on the GPU (1), and the bundled
// skinned hand (2: assets/hand/skin.glb, 27,452 triangles; 3: the same
// with every triangle double-sided, as before the folding triangles were
// set apart; 4: every back face culled, holes where it folds: the floor;
// 3 and 4 BM_DrawSkin_Frame only). BM_EncodeVideo
// times the video encoders alone on rendered 480x480 frames of the hand.
// Results in docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/gl/video_writer.h"
#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"

namespace dactyl::gl {
namespace {

enum class Drawn {
  kSegments,
  kRigidSkin,
  kBundledSkin,
  kBundledSkinDoubleSided,
  kBundledSkinCulled
};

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
    if (drawn >= Drawn::kBundledSkin) {
      Result<Skin> bundled =
          LoadGltfSkin(std::string(DACTYL_SOURCE_DIR) + "/assets/hand/skin.glb", model, nullptr);
      if (!bundled.ok()) {
        *error = bundled.problems.ToString();
        return false;
      }
      skin = std::move(*bundled.value);
      // Tiny: its joints and one triangle, our CPU work alone.
      if (tiny) skin.mesh.indices.resize(3);
    }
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

// The CPU time of Draw at 480x480 for what `drawn` says (`tiny`: one
// triangle a segment, or the skin's joints with one triangle: our CPU work
// alone, without llvmpipe's vertex shading).
void TimeDraw(benchmark::State& state, bool tiny, Drawn drawn) {
  Scene scene;
  std::string error;
  if (!scene.Init(480, &error, tiny, drawn)) {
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

// A whole size x size frame of what `drawn` says, finished and read back.
void TimeFrame(benchmark::State& state, int size, Drawn drawn) {
  Scene scene;
  std::string error;
  if (!scene.Init(size, &error, false, drawn)) {
    state.SkipWithError(error.c_str());
    return;
  }
  Image image;
  RenderOptions options;
  if (drawn == Drawn::kBundledSkinDoubleSided) options.skin_culling = SkinCulling::kNone;
  if (drawn == Drawn::kBundledSkinCulled) options.skin_culling = SkinCulling::kAll;
  for (auto _ : state) {
    scene.target.Bind();
    scene.renderer->Draw(scene.nodes.data(), scene.camera, size, size, options);
    scene.target.Read(&image);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = scene.renderer->triangle_count();
  if (scene.renderer->has_skin()) {
    state.counters["double_sided"] =
        drawn == Drawn::kBundledSkinDoubleSided ? scene.renderer->triangle_count()
        : drawn == Drawn::kBundledSkinCulled    ? 0
                                             : scene.renderer->skin_double_sided_triangle_count();
  }
}

// Argument 1: one triangle a segment (17 draw calls, our CPU work alone).
void BM_DrawHand_Cpu(benchmark::State& state) {
  TimeDraw(state, state.range(0) == 1, Drawn::kSegments);
}
BENCHMARK(BM_DrawHand_Cpu)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_DrawHand_Frame(benchmark::State& state) {
  TimeFrame(state, static_cast<int>(state.range(0)), Drawn::kSegments);
}
BENCHMARK(BM_DrawHand_Frame)->Arg(240)->Arg(480)->Unit(benchmark::kMillisecond)->UseRealTime();

// First argument: what is drawn (Drawn: segments, rigid skin, the bundled
// skin); second: 1 for the tiny form (TimeDraw).
void BM_DrawSkin_Cpu(benchmark::State& state) {
  TimeDraw(state, state.range(1) == 1, static_cast<Drawn>(state.range(0)));
}
BENCHMARK(BM_DrawSkin_Cpu)
    ->ArgsProduct({{0, 1, 2}, {0}})
    ->Args({0, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMicrosecond);

// A whole 480x480 frame, finished and read back (wall time).
void BM_DrawSkin_Frame(benchmark::State& state) {
  TimeFrame(state, 480, static_cast<Drawn>(state.range(0)));
}
BENCHMARK(BM_DrawSkin_Frame)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime();

// Encoding 480x480 frames of the bundled hand moving its index finger (50
// frames, rendered once) into a video: argument 0 H.264 in MP4, 1 VP9 in
// WebM, both as dactyl render --video writes them. Items are frames.
void BM_EncodeVideo(benchmark::State& state) {
  Scene scene;
  std::string error;
  if (!scene.Init(480, &error, false, Drawn::kBundledSkin)) {
    state.SkipWithError(error.c_str());
    return;
  }
  std::vector<Image> frames(50);
  for (size_t i = 0; i < frames.size(); ++i) {
    Phase pose;
    pose[Dof::kIndex1x] = 90.f * i / frames.size();
    pose[Dof::kMiddle1x] = 90.f - 90.f * i / frames.size();
    ComputeForwardKinematics(scene.model, pose, scene.nodes.data(), scene.model.node_count());
    scene.target.Bind();
    scene.renderer->Draw(scene.nodes.data(), scene.camera, 480, 480, {});
    scene.target.Read(&frames[i]);
  }
  const std::string path = std::string("/tmp/dactyl_bench_") + std::to_string(getpid()) +
                           (state.range(0) == 0 ? ".mp4" : ".webm");
  for (auto _ : state) {
    VideoWriter video;
    Problems p = video.Open(path, 480, 480, 25);
    for (const Image& f : frames) p.Append(video.AddFrame(f));
    p.Append(video.Finish());
    if (p.HasErrors()) {
      state.SkipWithError(p.ToString().c_str());
      break;
    }
  }
  unlink(path.c_str());
  state.SetItemsProcessed(state.iterations() * int64_t(frames.size()));
}
BENCHMARK(BM_EncodeVideo)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dactyl::gl

BENCHMARK_MAIN();
