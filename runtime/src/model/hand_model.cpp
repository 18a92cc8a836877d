// SPDX-License-Identifier: MIT
#include "dactyl/model/hand_model.h"

#include "dactyl/model/dof.h"

namespace dactyl {

int HandModel::FindNode(const std::string& name) const {
  for (int i = 0; i < node_count(); ++i) {
    if (nodes_[i].name == name) return i;
  }
  return -1;
}

bool HandModel::Set(std::vector<HandNode> nodes, float dip_factor) {
  std::vector<Channel> channels;
  std::vector<ChannelFactor> factors;
  std::vector<int> begin{0};
  std::vector<JointShape> shapes;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    const HandNode& node = nodes[i];
    if (node.parent >= i || (node.parent < 0 && i != 0)) return false;
    for (const Channel& c : node.channels) {
      if (c.dof < 0 || c.dof >= kDofCount || c.axis < 0 || c.axis > 2) {
        return false;
      }
      channels.push_back(c);
      constexpr float kDegToRad = 0.0174532925199432958f;
      factors.push_back({c.dof, c.scale * (c.kind == Channel::Kind::kRotate ? kDegToRad : 1.f)});
    }
    begin.push_back(static_cast<int>(channels.size()));
    auto rotates_about = [&](size_t k, int axis) {
      return node.channels[k].kind == Channel::Kind::kRotate && node.channels[k].axis == axis;
    };
    JointShape shape = JointShape::kGeneric;
    if (node.parent >= 0 && !node.has_rest) {
      if (node.offset.x == 0 && node.offset.z == 0 && node.channels.size() == 1 &&
          rotates_about(0, 0)) {
        shape = JointShape::kHinge;
      } else if (node.channels.size() == 2 && rotates_about(0, 2) && rotates_about(1, 0)) {
        shape = JointShape::kKnuckle;
      }
    }
    shapes.push_back(shape);
  }
  nodes_ = std::move(nodes);
  dip_factor_ = dip_factor;
  channels_ = std::move(channels);
  channel_factors_ = std::move(factors);
  channel_begin_ = std::move(begin);
  joint_shapes_ = std::move(shapes);
  return true;
}

}  // namespace dactyl
