// SPDX-License-Identifier: MIT
// A spelled text as a glTF 2.0 asset: the hand's node hierarchy with the
// segment meshes and one skin material, and one animation of the spelling
// (a rotation channel for every node that turns, a translation channel for
// the ones that move), sampled at a stated rate from the same timeline the
// player plays. The letters and their times are in the animation's extras:
//   "extras": {"text": "HELLO", "letters": [{"text": "H", "start": 0,
//              "hold_start": 0.12, "hold_end": 0.25, "end": 0.29}, ...]}
// A left hand is the right one mirrored (x -> -x), baked into the meshes,
// the node translations and the rotations: no negative scale.
//
// Two forms: BuildSkinnedGltf writes the hand as one skinned mesh and an
// armature (what `dactyl export` writes by default), BuildGltf as the rigid
// segment meshes, one a node (`--mesh segments`).
#ifndef DACTYL_EXPORT_GLTF_EXPORT_H_
#define DACTYL_EXPORT_GLTF_EXPORT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/timeline.h"
#include "dactyl/problem.h"
#include "dactyl/progress.h"

namespace dactyl {

struct GltfOptions {
  float fps = 60;     // Samples a second of the animation (plus the last key).
  bool left = false;  // Mirror into a left hand.
  std::string name = "Dactyl hand";
  // Told how many samples of the animation are taken (the sampling and FK
  // are what takes the time of a long text); returning false stops the
  // build, which then returns an empty asset (no JSON).
  ProgressHook progress;
};

// The asset: its JSON and its one binary buffer.
struct GltfAsset {
  std::string json;
  std::vector<uint8_t> bin;
  int nodes = 0;       // glTF nodes.
  int joints = 0;      // Joints of the skin (0: the segments export).
  int samples = 0;     // Keyframes of the animations, all together.
  float duration = 0;  // Seconds (of all the animations, one after another).
  int animations = 0;  // glTF animations (0 for a rest-only asset).
};

// `text` is the spelled text (for the extras; the letters' byte ranges in
// the timeline point into it). `meshes` has one mesh a node, as
// LoadHandMeshes gives them.
GltfAsset BuildGltf(const HandModel& model, const std::vector<Mesh>& meshes,
                    const Timeline& timeline, const std::string& text,
                    const GltfOptions& options = {});

// The skinned form: one mesh (POSITION, NORMAL, COLOR_0 when skin.colors is
// given, JOINTS_0 and WEIGHTS_0) bound to one glTF skin whose joints are
// nodes named as skin.joints, under one root node named options.name; the
// mesh's node is that root's sibling (glTF ignores a skinned mesh node's
// own placement, so it stands at the scene's root). The joint nodes hold
// the bind pose; the animation turns them (a rotation channel for every
// joint that turns, a translation one for those that move), its samples
// the joints' placements from PoseSkinJoints, made local to their parents.
// A timeline of zero length gives a rigged hand in its bind pose with no
// animation, the same bytes for the same input. `skin` must pass
// ValidateSkin for `model`.
GltfAsset BuildSkinnedGltf(const HandModel& model, const Skin& skin, const Timeline& timeline,
                           const std::string& text, const GltfOptions& options = {});

// Writes `asset` as a binary .glb, or as a .gltf with its buffer in a .bin
// file beside it (the same name), by the path's extension; atomically
// (never a half-written file). Problems name the path.
Problems WriteGltf(const std::string& path, const GltfAsset& asset);

// The length of a .glb file with a JSON chunk of `json_bytes` (padded to 4
// bytes) and a binary chunk of `bin_bytes`, headers included, or 0 when it
// does not fit the format's 32-bit length fields (a .glb holds at most
// 4,294,967,295 bytes).
uint64_t GlbLength(uint64_t json_bytes, uint64_t bin_bytes);

// The .bin file WriteGltf writes beside the .gltf `path`: "hello.gltf" ->
// "hello.bin".
std::string GltfBufferPath(const std::string& path);

}  // namespace dactyl

#endif  // DACTYL_EXPORT_GLTF_EXPORT_H_
