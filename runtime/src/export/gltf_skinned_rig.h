// SPDX-License-Identifier: MIT
// The skinned hand as glTF, built in steps: the mesh, the skin and the
// joints' nodes first, then any number of animations, each a stretch of a
// timeline sampled into the joints' local placements. BuildSkinnedGltf
// writes one animation (the spelling), BuildSkinnedAlphabetGltf two a
// letter. Private to dactyl_core.
#ifndef DACTYL_EXPORT_GLTF_SKINNED_RIG_H_
#define DACTYL_EXPORT_GLTF_SKINNED_RIG_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_export.h"
#include "export/gltf_builder.h"

namespace dactyl::gltf {

// One animation: its name, its sample times (from 0), every joint's local
// rotations (x, y, z, w a sample) and translations at those times, the
// corrective shapes' amounts (the morph targets' weights), and its extras.
struct SkinnedClip {
  std::string name;
  std::vector<float> times;
  std::vector<std::vector<float>> rotations, translations;  // One a joint.
  // The skin's corrective shapes' amounts, all of them a sample.
  std::vector<float> corrective_amounts;
  nlohmann::json extras;
};

class SkinnedRig {
 public:
  // The mesh in the bind pose, the skin, the joints' nodes under the root
  // named options.name and the mesh's node; mirrored when options.left.
  // `skin` must pass ValidateSkin for `model`; both must outlive the rig.
  SkinnedRig(const HandModel& model, const Skin& skin, const GltfOptions& options);

  SkinnedRig(const SkinnedRig&) = delete;
  SkinnedRig& operator=(const SkinnedRig&) = delete;

  // Samples `timeline` from `from` to `to` seconds (0 <= from < to <=
  // Duration()) every 1/options.fps and at `to` into `clip` (its times,
  // rotations and translations); the clip's time 0 is `from`. `progress`
  // is told the samples taken of the clip's; false when it stopped the
  // sampling.
  bool Sample(const Timeline& timeline, float from, float to, SkinnedClip* clip,
              const ProgressHook& progress = {}) const;

  // Adds `clips` as animations in their order, each with a channel for
  // every joint that leaves the bind pose in any of them (so that any clip
  // played alone sets the whole hand), all LINEAR. A clip with no channel
  // (the hand never leaves the bind pose anywhere) gives no animation.
  void AddAnimations(const std::vector<SkinnedClip>& clips);

  // The asset; the rig is spent.
  GltfAsset Finish();

 private:
  const HandModel& model_;
  const Skin& skin_;
  const GltfOptions& options_;
  nlohmann::json gltf_;
  BufferBuilder buffer_;
  std::vector<Quat> bind_rotation_;
  std::vector<Vec3> bind_translation_;
  std::vector<Transform> rest_;  // The model's FK in the rest pose.
  int samples_ = 0;
  float duration_ = 0;
  int animations_ = 0;
};

}  // namespace dactyl::gltf

#endif  // DACTYL_EXPORT_GLTF_SKINNED_RIG_H_
