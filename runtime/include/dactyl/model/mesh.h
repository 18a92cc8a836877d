// SPDX-License-Identifier: MIT
// A triangle mesh of one hand segment, in the segment's own frame (its
// origin at its joint, the segment along +y), in metres.
#ifndef DACTYL_MODEL_MESH_H_
#define DACTYL_MODEL_MESH_H_

#include <cstdint>
#include <vector>

#include "dactyl/model/transform.h"

namespace dactyl {

struct Mesh {
  std::vector<Vec3> positions;    // One per vertex (m).
  std::vector<Vec3> normals;      // One unit normal per vertex.
  std::vector<uint32_t> indices;  // Three per triangle, counter-clockwise
                                  // seen from outside.

  int triangle_count() const { return static_cast<int>(indices.size() / 3); }
};

}  // namespace dactyl

#endif  // DACTYL_MODEL_MESH_H_
