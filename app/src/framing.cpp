// SPDX-License-Identifier: MIT
#include "dactyl/app/framing.h"

#include <algorithm>
#include <vector>

#include "dactyl/model/forward_kinematics.h"

namespace dactyl::app {

HandExtent MeasureHand(const HandModel& model, const Phase& pose) {
  std::vector<Transform> nodes(model.node_count());
  HandExtent box;
  if (!ComputeForwardKinematics(model, pose, nodes.data(), model.node_count())) return box;
  for (int i = 0; i < model.node_count(); ++i) {
    if (model.nodes()[i].parent < 0) continue;  // The forearm.
    const Vec3 tip = nodes[i].Apply({0, model.nodes()[i].length, 0});
    for (const Vec3& p : {nodes[i].t, tip}) {
      if (box.empty) {
        box.lo = box.hi = p;
        box.empty = false;
      }
      box.lo = {std::min(box.lo.x, p.x), std::min(box.lo.y, p.y), std::min(box.lo.z, p.z)};
      box.hi = {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y), std::max(box.hi.z, p.z)};
    }
  }
  return box;
}

void FrameHand(const HandModel& model, const Phase& pose, bool left, gl::Camera* camera) {
  const HandExtent box = MeasureHand(model, pose);
  if (box.empty) return;
  const Vec3 c = box.Centre();
  camera->set_target(glm::vec3(left ? -c.x : c.x, c.y, c.z));
}

}  // namespace dactyl::app
