// SPDX-License-Identifier: MIT
#include "naive_forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace dactyl::testing {
namespace {

glm::mat4 ToMat4(const Transform& t) {
  glm::mat4 m(1.f);
  m[0] = glm::vec4(t.x.x, t.x.y, t.x.z, 0);
  m[1] = glm::vec4(t.y.x, t.y.y, t.y.z, 0);
  m[2] = glm::vec4(t.z.x, t.z.y, t.z.z, 0);
  m[3] = glm::vec4(t.t.x, t.t.y, t.t.z, 1);
  return m;
}

}  // namespace

void NaiveForwardKinematics(const HandModel& model, const Phase& phase,
                            std::vector<glm::mat4>* out) {
  const std::vector<HandNode>& nodes = model.nodes();
  out->assign(nodes.size(), glm::mat4(1.f));
  for (size_t i = 0; i < nodes.size(); ++i) {
    const HandNode& node = nodes[i];
    glm::mat4 m = node.parent < 0 ? glm::mat4(1.f) : (*out)[node.parent];
    m = m * glm::translate(glm::mat4(1.f), glm::vec3(node.offset.x, node.offset.y, node.offset.z));
    m = m * ToMat4(node.rest);
    for (const Channel& c : node.channels) {
      glm::vec3 axis(0.f);
      axis[c.axis] = 1.f;
      const float value = phase[c.dof] * c.scale;
      if (c.kind == Channel::Kind::kRotate) {
        m = m * glm::rotate(glm::mat4(1.f), glm::radians(value), axis);
      } else {
        m = m * glm::translate(glm::mat4(1.f), axis * value);
      }
    }
    (*out)[i] = m;
  }
}

float MaxDifference(const Transform& a, const glm::mat4& b) {
  const Vec3 cols[4] = {a.x, a.y, a.z, a.t};
  float worst = 0;
  for (int c = 0; c < 4; ++c) {
    worst = std::max({worst, std::fabs(cols[c].x - b[c][0]), std::fabs(cols[c].y - b[c][1]),
                      std::fabs(cols[c].z - b[c][2])});
  }
  return worst;
}

}  // namespace dactyl::testing
