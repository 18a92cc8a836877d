// SPDX-License-Identifier: MIT
// Reading segment meshes: Wavefront OBJ, as in the paper, through
// tinyobjloader. Also reads the paper's simplified OBJ (with its
// `usemap skin.jpg` lines). OBJ lengths are in millimetres, like the
// hand-model file; meshes come back in metres.
#ifndef DACTYL_IO_MESH_IO_H_
#define DACTYL_IO_MESH_IO_H_

#include <string>
#include <string_view>
#include <vector>

#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/problem.h"

namespace dactyl {

// Parses OBJ text; `path` names the file in problems. Faces with more than
// three corners are triangulated; a mesh without normals gets smooth
// per-vertex normals; vertices are merged so that each (position, normal)
// pair appears once.
Result<Mesh> ParseObjMesh(std::string_view obj, const std::string& path);
Result<Mesh> LoadObjMesh(const std::string& path);

// The mesh of every node of `model` (empty for a node without a mesh file),
// loaded from the folder of the hand-model file `model_path`.
Result<std::vector<Mesh>> LoadHandMeshes(const HandModel& model, const std::string& model_path);

}  // namespace dactyl

#endif  // DACTYL_IO_MESH_IO_H_
