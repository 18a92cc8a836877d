// SPDX-License-Identifier: MIT
// HandModel: the hand as a tree of joints and segments.
//
// The hand-model file (assets/hand/hand.json, see docs/file-formats.md) lists
// the nodes: the forearm (the root), the palm and three segments for the
// thumb and for each finger. Each node has a parent, the offset of its joint
// from the parent's joint, a fixed rest rotation and the channels that the
// DOFs drive. Nodes are stored parents before children, so forward
// kinematics is one forward loop. Loading the topology from a file is what
// makes a different hand (the paper's future work) a data change.
#ifndef DACTYL_MODEL_HAND_MODEL_H_
#define DACTYL_MODEL_HAND_MODEL_H_

#include <string>
#include <vector>

#include "dactyl/model/transform.h"

namespace dactyl {

// How one DOF moves one node: a rotation about, or a translation along, one
// axis of the node's own frame.
struct Channel {
  enum class Kind { kRotate, kTranslate };
  Kind kind = Kind::kRotate;
  int dof = 0;      // Index of the driving DOF.
  int axis = 0;     // 0 = x, 1 = y, 2 = z of the node's frame.
  float scale = 1;  // Multiplies the DOF value; carries the axis' sign, the
                    // DIP factor, and cm -> m for translations.
};

struct HandNode {
  std::string name;               // "index_1", "palm", ...
  int parent = -1;                // Index of the parent node; -1 for the root.
  Vec3 offset;                    // Joint position in the parent's frame (m).
  Transform rest;                 // Fixed rotation at the joint (t is zero).
  bool has_rest = false;          // False when `rest` is the identity.
  std::vector<Channel> channels;  // Applied in order after `rest`.
  std::string mesh;               // Mesh file, relative to the model file.
  float length = 0;               // Segment length along its +y axis (m).
  float radius = 0;               // Collision capsule radius (m).
};

// Per-channel data the FK loop needs, derived by HandModel::Set.
struct ChannelFactor {
  int dof = 0;
  float factor = 0;  // Multiplies the DOF value: scale, and deg -> rad.
};

class HandModel {
 public:
  // Nodes in parent-before-child order.
  const std::vector<HandNode>& nodes() const { return nodes_; }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  // Index of the node named `name`, or -1.
  int FindNode(const std::string& name) const;
  // DIP = dip_factor x PIP (the paper uses 1, anatomy about 2/3).
  float dip_factor() const { return dip_factor_; }
  // Every node's channels in one array, node by node: node i owns
  // channels()[channel_begin(i)] up to channels()[channel_begin(i + 1)].
  const std::vector<Channel>& channels() const { return channels_; }
  int channel_begin(int node) const { return channel_begin_[node]; }
  int channel_count() const { return static_cast<int>(channels_.size()); }
  // channels()[k].dof and the factor turning its value into radians (for
  // rotations) or metres (for translations).
  const std::vector<ChannelFactor>& channel_factors() const { return channel_factors_; }
  // The shape of node i's joint, for FK's short paths (derived by Set).
  enum class JointShape : char {
    kGeneric,
    kHinge,    // Offset along the parent's y, one rotation about x: the
               // middle and distal segments of every digit.
    kKnuckle,  // No rest rotation, a rotation about z then one about x: the
               // finger MCPs.
  };
  JointShape joint_shape(int node) const { return joint_shapes_[node]; }

  // Builds a model; returns false (and leaves the model unchanged) when a
  // parent does not come before its child or a channel names no DOF. The
  // loader in hand_model_io.h reports such problems with file and line.
  bool Set(std::vector<HandNode> nodes, float dip_factor);

 private:
  std::vector<HandNode> nodes_;
  float dip_factor_ = 1;
  std::vector<Channel> channels_;
  std::vector<ChannelFactor> channel_factors_;
  std::vector<int> channel_begin_{0};
  std::vector<JointShape> joint_shapes_;
};

}  // namespace dactyl

#endif  // DACTYL_MODEL_HAND_MODEL_H_
