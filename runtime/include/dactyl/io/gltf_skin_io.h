// SPDX-License-Identifier: MIT
// Reading a rigged hand from glTF 2.0 (.glb, or .gltf with an external or
// data-URI buffer) into a Skin in the hand model's space (skin.h), and the
// small mapping file that tells how a foreign rig sits on our model.
//
// Without a mapping file, the glTF is taken to be in our space already and
// its joints follow the nodes of the same name (the bundled skin is written
// that way). A foreign hand (the WebXR generic hand, say) comes with a
// mapping file (docs/file-formats.md, "Rigged hands"): its placement
// brings the foreign space into ours, its joints say which of our nodes each
// foreign joint follows, the parent tree where the glTF has none (rigs whose
// joints are all children of one node) and a rest-pose correction, so that
// our rest pose looks like ours.
#ifndef DACTYL_IO_GLTF_SKIN_IO_H_
#define DACTYL_IO_GLTF_SKIN_IO_H_

#include <map>
#include <string>
#include <string_view>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/skin.h"
#include "dactyl/model/transform.h"
#include "dactyl/problem.h"

namespace dactyl {

// One foreign joint's entry in a mapping file.
struct HandMapJoint {
  std::string node;      // Our node it follows; empty: fixed to its parent.
  std::string parent;    // Its parent joint (a foreign name); empty: as in the glTF.
  Transform correction;  // Rest-pose correction in the joint's frame (rotation only).
  int line = 0;          // Line of the entry in the mapping file.
};

// A mapping file: foreign space -> ours is p' = scale * rotation(p) + translation,
// after x -> -x when the rig is a left hand (`mirror`): our model is a right
// hand, and a left rig worn on it is its mirror image (drawn with --left, the
// renderer's mirror gives back the rig as it was made).
struct HandMap {
  std::string path;                            // The file, for problems found later with the glTF.
  bool mirror = false;                         // A left hand: x -> -x first.
  Transform placement;                         // Rotation and translation (metres).
  float scale = 1;                             // Uniform, > 0.
  std::map<std::string, HandMapJoint> joints;  // By foreign joint name.
};

// Reads a mapping file (JSON). Problems carry the file and line: wrong types,
// missing fields, a parent cycle. Node and joint names are checked by
// LoadGltfSkin, which knows the model and the glTF.
Result<HandMap> ParseHandMap(std::string_view json, const std::string& path);
Result<HandMap> LoadHandMap(const std::string& path);

// Reads the first skinned mesh of a glTF file (all its primitives merged;
// triangles only) into a skin in our model's space, mapped by `map` (or, when
// null, by joint names). Each vertex keeps its four largest weights,
// renormalised. Every problem (a file that is not glTF, a glTF without a skin,
// an accessor or index out of range, too many joints, a name the map gives
// that the model or the glTF lacks) comes back as an error naming the file;
// nothing is read past a buffer. The result passes ValidateSkin.
Result<Skin> LoadGltfSkin(const std::string& path, const HandModel& model, const HandMap* map);

// As LoadGltfSkin, from the file's bytes; `path` names it in problems and
// its folder holds external buffers.
Result<Skin> ParseGltfSkin(std::string_view bytes, const std::string& path, const HandModel& model,
                           const HandMap* map);

}  // namespace dactyl

#endif  // DACTYL_IO_GLTF_SKIN_IO_H_
