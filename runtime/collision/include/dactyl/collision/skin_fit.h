// SPDX-License-Identifier: MIT
// How closely the collision capsules follow the skin: so that what the
// sweep calls touching is what the viewer sees touching.
//
// The skin a capsule stands for is the skin bound (with at least
// `min_weight`) to the capsule's node and nearer to this capsule than to
// the node's others. Two distances are measured at a pose, both along the
// skin's normal: from each such skin vertex to the capsule's surface, and
// from each exposed point of the capsule's surface (sampled; not inside
// another capsule) to the skin it stands for. The fillets where two parts
// meet (the wrist, the thenar pad, the webs) are skin bound to both and
// are not measured.
#ifndef DACTYL_COLLISION_SKIN_FIT_H_
#define DACTYL_COLLISION_SKIN_FIT_H_

#include <vector>

#include "dactyl/collision/collision.h"
#include "dactyl/model/skin.h"
#include "dactyl/model/transform.h"

namespace dactyl {

inline constexpr float kSkinFitTolerance = 0.0015f;  // 1.5 mm
inline constexpr float kSkinFitMinWeight = 0.99f;

struct CapsuleFit {
  int capsule = 0;            // Index into CollisionModel::capsules().
  int skin_vertices = 0;      // Skin vertices it stands for.
  int surface_samples = 0;    // Exposed points of its surface measured.
  float skin_to_capsule = 0;  // Largest distance, metres.
  float capsule_to_skin = 0;  // Largest distance, metres.
  float worst() const {
    return skin_to_capsule > capsule_to_skin ? skin_to_capsule : capsule_to_skin;
  }
};

// The fit of every capsule at the pose given by `nodes` (FK) with the skin
// posed there: `positions` and `normals` from SkinVertices.
std::vector<CapsuleFit> MeasureSkinFit(const CollisionModel& collisions, const Skin& skin,
                                       const std::vector<int>& tint_nodes, const Transform* nodes,
                                       const std::vector<Vec3>& positions,
                                       const std::vector<Vec3>& normals,
                                       float min_weight = kSkinFitMinWeight);

}  // namespace dactyl

#endif  // DACTYL_COLLISION_SKIN_FIT_H_
