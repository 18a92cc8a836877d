// SPDX-License-Identifier: MIT
// dactyl_gltf_reference DIR TEXT FPS [--left] [--letter-clip]: what the
// exported hand must look like, for the checks in tests/js
// (three_check.mjs --reference):
// TEXT spelled with the alphabet DIR as `dactyl export` spells it, and at
// three sample times (whole multiples of 1/FPS, so that a player
// interpolating the samples lands on one) the index fingertip by our FK
// (the index_3 node's frame applied to (0, length, 0)) and, by CPU skinning
// of the skin the CLI exports, the position of the skin vertex farthest
// along that segment, and the duration those times lie in. Prints one JSON
// object on stdout. With --letter-clip TEXT is one letter and the times lie
// in its clip of `dactyl export --alphabet` (the letter spelled alone, up
// to the end of its hold), and the duration is that clip's. With
// --corrected the vertex is instead the one the skin's corrective shapes
// move farthest (three.js must apply the morph targets too), placed by the
// linear blend skinning glTF prescribes (the vertex blends the palm and
// the forearm, where our dual quaternions put it 3.2 mm elsewhere at the
// wrist's limit), and the run fails unless some sample time gives a shape
// more than half its amount.
// dactyl_gltf_reference --rest FILE.glb: writes the rest-only skinned asset
// (no animation: what the hand-mesh generator writes as skin.glb), for the
// validator.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dactyl/app/load_report.h"
#include "dactyl/export/gltf_export.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "spelled_reference.h"

using namespace dactyl;  // NOLINT: a test program.

namespace {

int WriteRestOnly(const std::string& path) {
  const std::string data = FindDataDir();
  const std::optional<HandModel> model = app::LoadHandOrReport(data);
  if (!model) return 1;
  const std::optional<Skin> skin = app::LoadSkinOrReport(*model, data, app::HandMeshChoice{});
  if (!skin) return 1;
  const Problems written = WriteGltf(path, BuildSkinnedGltf(*model, *skin, Timeline{}, ""));
  if (written.HasErrors()) {
    std::fprintf(stderr, "%s\n", written.ToString().c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--rest") return WriteRestOnly(argv[2]);
  const std::optional<testing::SpelledReference> spelled = testing::LoadSpelledReference(
      argc, argv,
      "usage: dactyl_gltf_reference DIR TEXT FPS [--left] [--letter-clip] | --rest FILE.glb\n");
  if (!spelled) return argc < 4 ? 2 : 1;
  bool letter_clip = false, corrected = false;
  for (int i = 4; i < argc; ++i) {
    letter_clip = letter_clip || std::string(argv[i]) == "--letter-clip";
    corrected = corrected || std::string(argv[i]) == "--corrected";
  }
  const bool left = spelled->left;
  const float fps = spelled->fps;
  const HandModel* model = &spelled->model;
  const Timeline& timeline = spelled->timeline;
  const std::optional<Skin> skin =
      app::LoadSkinOrReport(*model, spelled->data, app::HandMeshChoice{});
  if (!skin) return 1;
  const int node = model->FindNode("index_3");
  int joint = -1;
  for (int j = 0; j < skin->joint_count(); ++j) {
    if (skin->joints[j].node == node) joint = j;
  }
  if (node < 0 || joint < 0 || timeline.Duration() <= 0) return 1;
  if (letter_clip && timeline.letters.size() != 1) {
    std::fprintf(stderr, "dactyl_gltf_reference: --letter-clip: '%s' is not one letter\n", argv[2]);
    return 2;
  }
  const float duration = letter_clip ? timeline.letters[0].hold_end : timeline.Duration();
  const float length = model->nodes()[node].length;
  // The vertex bound wholly to the joint farthest along its segment.
  const Transform to_joint = Inverse(skin->joints[joint].bind);
  int vertex = -1;
  float farthest = -INFINITY;
  for (int v = 0; v < skin->vertex_count(); ++v) {
    if (skin->joint_indices[v][0] != joint || skin->weights[v][0] < 1) continue;
    const float along = to_joint.Apply(skin->mesh.positions[v]).y;
    if (along > farthest) farthest = along, vertex = v;
  }
  if (corrected) {
    float most = 0;
    for (const SkinCorrective& c : skin->correctives) {
      for (int v = 0; v < skin->vertex_count(); ++v) {
        if (Length(c.offsets[v]) > most) most = Length(c.offsets[v]), vertex = v;
      }
    }
    if (most <= 0) {
      std::fprintf(stderr,
                   "dactyl_gltf_reference: --corrected: the skin has no corrective shape\n");
      return 1;
    }
  }
  if (vertex < 0) return 1;

  const int n = model->node_count();
  std::vector<Transform> rest(n), now(n);
  ComputeForwardKinematics(*model, Phase{}, rest.data(), n);
  const float sign = left ? -1.f : 1.f;
  std::printf(
      "{\"joint\": \"index_3\", \"length\": %.9g, \"vertex\": %d, \"duration\": %.9g, "
      "\"samples\": [",
      length, vertex, duration);
  const float step = 1 / fps;
  const int last = static_cast<int>(std::floor(duration * fps));
  float most_amount = 0;
  for (int k = 0; k < 3; ++k) {
    const float t = static_cast<int>(std::lround(last * (0.3 + 0.25 * k))) * step;
    Phase pose;
    SampleTimeline(timeline, t, &pose);
    ComputeForwardKinematics(*model, pose, now.data(), n);
    float amounts[kMaxSkinCorrectives] = {};
    CorrectiveAmounts(*skin, rest.data(), now.data(), amounts);
    for (float a : amounts) most_amount = std::max(most_amount, a);
    const Vec3 tip = now[node].Apply({0, length, 0});
    std::vector<Vec3> positions;
    SkinVerticesAt(*skin, rest.data(), now.data(), &positions, nullptr);
    Vec3 p = positions[vertex];
    if (corrected) {  // The shapes added to the bind pose, then blended linearly.
      Vec3 bind = skin->mesh.positions[vertex];
      for (size_t c = 0; c < skin->correctives.size(); ++c)
        bind = bind + skin->correctives[c].offsets[vertex] * amounts[c];
      std::vector<Transform> joints(skin->joint_count());
      PoseSkinJoints(*skin, rest.data(), now.data(), joints.data());
      p = Vec3{};
      for (int k = 0; k < kMaxSkinInfluences; ++k)
        p = p + joints[skin->joint_indices[vertex][k]].Apply(bind) * skin->weights[vertex][k];
    }
    std::printf(
        "%s{\"time\": %.9g, \"fingertip\": [%.9g, %.9g, %.9g], \"vertex\": [%.9g, %.9g, %.9g]}",
        k == 0 ? "" : ", ", t, sign * tip.x, tip.y, tip.z, sign * p.x, p.y, p.z);
  }
  std::printf("]}\n");
  if (corrected && most_amount <= 0.5f) {
    std::fprintf(stderr,
                 "dactyl_gltf_reference: --corrected: no sample gives a corrective shape "
                 "more than half its amount (at most %g)\n",
                 most_amount);
    return 1;
  }
  return 0;
}
