// SPDX-License-Identifier: MIT
// Skin: one continuous triangle mesh over the whole hand, bound to joints
// that follow the hand model's nodes (the paper's second problem, the
// deformation of the body: skin points bound to bones).
//
// Everything is in the hand model's space and units (metres, the right
// hand, the rest pose): a foreign rig is brought into it when it is loaded
// (gltf_skin_io.h). A skin's joints may be more than the model's nodes (a
// foreign hand's metacarpals and tips); each either follows one node or is
// fixed to its parent. Posing, for joint j that follows node n:
//   rotation(j) = R_n(pose) * R_n(rest)^T * R_j(bind) * correction_j
//   origin(j)   = carried rigidly by its parent joint from its bind
//                 position (the root: by its node),
// so a skin whose joints are the model's nodes, bound at the rest pose,
// moves exactly as forward kinematics, and a foreign hand keeps its own
// bone lengths while its joints turn as ours do. A joint that follows no
// node keeps its bind placement relative to its parent.
#ifndef DACTYL_MODEL_SKIN_H_
#define DACTYL_MODEL_SKIN_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/transform.h"

namespace dactyl {

inline constexpr int kMaxSkinInfluences = 4;
// The skin's albedo (linear RGB) where a skin gives no colours.
inline constexpr Vec3 kSkinAlbedo{0.80f, 0.52f, 0.38f};
// The most joints a skin may have (the renderer's uniform arrays).
inline constexpr int kMaxSkinJoints = 64;

struct SkinJoint {
  std::string name;      // The rig's own name ("index_1", "wrist", ...).
  int parent = -1;       // Index of the parent joint (before this one); -1: root.
  Transform bind;        // Model-space placement in the bind pose (rigid).
  int node = -1;         // The hand-model node it follows; -1: fixed to its parent.
  Transform correction;  // Rest-pose correction, in the joint's frame (rotation).
};

// The most corrective shapes a skin may have (the renderer's attributes).
inline constexpr int kMaxSkinCorrectives = 4;

// A corrective shape (pose-space deformation): offsets of the bind-pose
// skin that grow as a node turns away from the rest pose relative to its
// parent. The turn is how far it swings the node's long axis (y, in its
// rest frame) about `axis` (for axis x: toward +z, the palm: the flexion
// of the wrist or of the thumb's CMC, whatever their other DOFs). Its
// amount is 0 up to `from` radians of that swing, 1 from `to` on, linear
// between; both may be negative (to < from).
// Its offsets are added to the bind-pose positions and normals, weighted
// by the amount, before skinning; so a skin bound at the rest pose keeps
// its rest shape, and at the pose it was made for moves where linear
// or dual-quaternion blending alone would fold it.
struct SkinCorrective {
  std::string name;    // What it corrects: "wrist_x 80".
  int node = -1;       // The hand-model node whose turn drives it (not the root).
  int parent = -1;     // That node's parent.
  Vec3 axis{1, 0, 0};  // Unit, in the node's rest frame, across its y.
  float from = 0, to = 0;
  std::vector<Vec3> offsets;         // One a vertex (metres, model space).
  std::vector<Vec3> normal_offsets;  // One a vertex.
};

struct Skin {
  Mesh mesh;  // Bind-pose positions and normals (model space, metres).
  // Per vertex: up to four joints and their weights (summing to 1; unused
  // slots have weight 0).
  std::vector<std::array<uint8_t, kMaxSkinInfluences>> joint_indices;
  std::vector<std::array<float, kMaxSkinInfluences>> weights;
  // Per vertex, optional (empty: all skin): the albedo (linear RGB), for
  // nails and palm creases.
  std::vector<Vec3> colors;
  std::vector<SkinJoint> joints;            // Parents before children.
  std::vector<SkinCorrective> correctives;  // At most kMaxSkinCorrectives.

  int vertex_count() const { return static_cast<int>(mesh.positions.size()); }
  int joint_count() const { return static_cast<int>(joints.size()); }
};

// The inverse of a rigid transform.
Transform Inverse(const Transform& t);

// A unit dual quaternion: the rotation `real` and the dual part `dual`,
// each (w, x, y, z); it moves p to real * p * conj(real) + 2 * dual * conj(real).
struct DualQuaternion {
  float real[4];
  float dual[4];
};

// The unit dual quaternion of a rigid transform (what SkinVertices blends
// and the renderer uploads). Either sign of `real` may come out: blending
// flips a quaternion into the first one's hemisphere.
DualQuaternion ToDualQuaternion(const Transform& t);

// True when the skin's arrays agree (one entry a vertex, indices in range,
// joints parents first, at most kMaxSkinJoints, nodes within `model`); else
// false with the reason in `why`.
bool ValidateSkin(const Skin& skin, const HandModel& model, std::string* why);

// The node a joint stands for when parts are tinted: its own node, or its
// nearest ancestor's (-1 when none follows a node).
std::vector<int> TintNodes(const Skin& skin);

// The joints' skinning transforms for a pose: joint j's placement at the
// pose times the inverse of its bind placement, so that a bind-pose vertex
// bound to j goes to transforms[j].Apply(v). `rest` and `pose` are the FK
// of the rest pose and of the pose (model.node_count() each); `transforms`
// has skin.joint_count() entries. No allocation.
void PoseSkinJoints(const Skin& skin, const Transform* rest, const Transform* pose,
                    Transform* transforms);

// How much of each of the skin's corrective shapes the pose takes, 0..1:
// `rest` and `pose` are the FK of the rest pose and of the pose
// (model.node_count() each); `amounts` has skin.correctives.size()
// entries. No allocation.
void CorrectiveAmounts(const Skin& skin, const Transform* rest, const Transform* pose,
                       float* amounts);

// CPU skinning (the tests, the capsule fit, the exports): every vertex's
// position and normal at the pose, by dual-quaternion blending of the
// joints' transforms (as the renderer's vertex shader does), after adding
// the corrective shapes' offsets by `amounts` (CorrectiveAmounts; nullptr:
// none).
void SkinVertices(const Skin& skin, const Transform* transforms, const float* amounts,
                  std::vector<Vec3>* positions, std::vector<Vec3>* normals);
// SkinVertices at the pose whose FK is `pose` (`rest`: the rest pose's),
// correctives and all: what the renderer draws.
void SkinVerticesAt(const Skin& skin, const Transform* rest, const Transform* pose,
                    std::vector<Vec3>* positions, std::vector<Vec3>* normals);

// A rigid skin made of the segment meshes: each node's mesh bound wholly
// to that node, joints = the model's nodes, bound at `rest` (the FK of the
// rest pose). It draws exactly as the segments do.
Skin SkinFromSegments(const HandModel& model, const std::vector<Mesh>& meshes,
                      const Transform* rest);

}  // namespace dactyl

#endif  // DACTYL_MODEL_SKIN_H_
