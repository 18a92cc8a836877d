// SPDX-License-Identifier: MIT
// Where a skin may fold over itself, so that the renderer can cull the
// back faces of the rest.
//
// A closed skin wound counter-clockwise seen from outside shows only its
// front faces, however it is posed, as long as it does not fold: back-face
// culling then changes nothing on screen. Where bent joints fold the skin,
// a folded triangle turns its back to the eye and may still be the nearest
// surface: culled, it leaves a hole. The skin folds where parts that turn
// far against each other share vertices: the heel of the hand, where the
// thumb's metacarpal, the palm and the forearm meet (the thenar pad when
// the thumb crosses the palm), and the webs. Such triangles are drawn
// double-sided; the rest culled. (The wrist's crease folds too, at the
// wrist's limits, but inward, where the skin around it hides it.)
#ifndef DACTYL_MODEL_SKIN_FOLDS_H_
#define DACTYL_MODEL_SKIN_FOLDS_H_

#include <cstdint>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"

namespace dactyl {

// The skin's triangles in the order the renderer draws them: those that
// may fold first (drawn double-sided), then the rest (back faces culled).
struct SkinFaceOrder {
  std::vector<uint32_t> indices;   // Three per triangle, as skin.mesh.indices.
  int double_sided_triangles = 0;  // The first ones in `indices`.
};

// True when every edge of `mesh` (vertices at the same position taken as
// one) is shared by exactly two triangles that run along it in opposite
// directions, and the enclosed volume is positive: a closed surface wound
// counter-clockwise seen from outside.
bool IsClosedAndOutward(const Mesh& mesh);

// The triangles of `skin` (bound to `model`) that may fold, by the rule:
// a triangle whose vertices are weighted to the heel (palm or forearm)
// together with the thumb (thumb_1 or a node below it: the thenar pad, the
// thumb's web) or with two other digits' nodes (the webs between fingers),
// or that a corrective shape moves (a vertex by more than 0.1 mm), or that
// faces against its vertices' normals in the bind pose; and every triangle
// sharing a vertex
// with one of those (the palm's skin beside the thenar fold turns too). A
// joint stands for its node or its nearest ancestor's (TintNodes). All
// triangles when the skin is not closed and outward (IsClosedAndOutward: a
// hole is seen through from behind) or the model has no palm or thumb_1
// (no roles to apply the rule by). One flag per triangle.
std::vector<bool> FoldingTriangles(const Skin& skin, const HandModel& model);

// The skin's triangles reordered by FoldingTriangles, the folding ones
// first, each set in its original order.
SkinFaceOrder OrderSkinFaces(const Skin& skin, const HandModel& model);

}  // namespace dactyl

#endif  // DACTYL_MODEL_SKIN_FOLDS_H_
