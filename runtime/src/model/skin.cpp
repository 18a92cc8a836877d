// SPDX-License-Identifier: MIT
#include "dactyl/model/skin.h"

#include <cmath>

namespace dactyl {
namespace {

Transform RotationOf(const Transform& t) { return {t.x, t.y, t.z, {0, 0, 0}}; }

Transform Transposed(const Transform& r) {
  return {{r.x.x, r.y.x, r.z.x}, {r.x.y, r.y.y, r.z.y}, {r.x.z, r.y.z, r.z.z}, {0, 0, 0}};
}

void QuatMul(const float* a, const float* b, float* out) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

// Shepperd's method: the quaternion of a rotation matrix.
void MatrixToQuat(const Transform& m, float* q) {
  const float m00 = m.x.x, m11 = m.y.y, m22 = m.z.z;
  const float trace = m00 + m11 + m22;
  if (trace > 0) {
    const float s = std::sqrt(trace + 1) * 2;
    q[0] = 0.25f * s;
    q[1] = (m.y.z - m.z.y) / s;
    q[2] = (m.z.x - m.x.z) / s;
    q[3] = (m.x.y - m.y.x) / s;
  } else if (m00 > m11 && m00 > m22) {
    const float s = std::sqrt(1 + m00 - m11 - m22) * 2;
    q[0] = (m.y.z - m.z.y) / s;
    q[1] = 0.25f * s;
    q[2] = (m.y.x + m.x.y) / s;
    q[3] = (m.z.x + m.x.z) / s;
  } else if (m11 > m22) {
    const float s = std::sqrt(1 + m11 - m00 - m22) * 2;
    q[0] = (m.z.x - m.x.z) / s;
    q[1] = (m.y.x + m.x.y) / s;
    q[2] = 0.25f * s;
    q[3] = (m.z.y + m.y.z) / s;
  } else {
    const float s = std::sqrt(1 + m22 - m00 - m11) * 2;
    q[0] = (m.x.y - m.y.x) / s;
    q[1] = (m.z.x + m.x.z) / s;
    q[2] = (m.z.y + m.y.z) / s;
    q[3] = 0.25f * s;
  }
}

// v rotated by the unit quaternion q.
Vec3 RotateByQuat(const float* q, Vec3 v) {
  const Vec3 u{q[1], q[2], q[3]};
  const Vec3 c = Cross(u, v) * 2.f;
  return v + c * q[0] + Cross(u, c);
}

}  // namespace

DualQuaternion ToDualQuaternion(const Transform& t) {
  DualQuaternion dq;
  MatrixToQuat(t, dq.real);
  const float tq[4] = {0, t.t.x, t.t.y, t.t.z};
  QuatMul(tq, dq.real, dq.dual);
  for (float& v : dq.dual) v *= 0.5f;
  return dq;
}

Transform Inverse(const Transform& t) {
  const Transform r = Transposed(t);
  const Vec3 inv_t = r.Rotate(t.t) * -1.f;
  return {r.x, r.y, r.z, inv_t};
}

bool ValidateSkin(const Skin& skin, const HandModel& model, std::string* why) {
  const size_t n = skin.mesh.positions.size();
  if (skin.mesh.normals.size() != n || skin.joint_indices.size() != n || skin.weights.size() != n ||
      (!skin.colors.empty() && skin.colors.size() != n)) {
    *why = "the skin's vertex arrays differ in length";
    return false;
  }
  if (skin.joints.empty() || skin.joint_count() > kMaxSkinJoints) {
    *why = "a skin needs 1 to " + std::to_string(kMaxSkinJoints) + " joints, not " +
           std::to_string(skin.joint_count());
    return false;
  }
  if (skin.mesh.indices.size() % 3 != 0) {
    *why = "the skin's index count is not a multiple of 3";
    return false;
  }
  for (uint32_t i : skin.mesh.indices) {
    if (i >= n) {
      *why =
          "a triangle of the skin names vertex " + std::to_string(i) + " of " + std::to_string(n);
      return false;
    }
  }
  for (int j = 0; j < skin.joint_count(); ++j) {
    const SkinJoint& joint = skin.joints[j];
    if (joint.parent >= j || joint.parent < -1) {
      *why = "joint '" + joint.name + "' does not come after its parent";
      return false;
    }
    if (joint.node < -1 || joint.node >= model.node_count()) {
      *why = "joint '" + joint.name + "' follows no node of the hand model";
      return false;
    }
  }
  if (skin.correctives.size() > static_cast<size_t>(kMaxSkinCorrectives)) {
    *why = "a skin has at most " + std::to_string(kMaxSkinCorrectives) +
           " corrective shapes, not " + std::to_string(skin.correctives.size());
    return false;
  }
  for (const SkinCorrective& c : skin.correctives) {
    if (c.offsets.size() != n || c.normal_offsets.size() != n) {
      *why = "corrective shape '" + c.name + "' has not one offset a vertex";
      return false;
    }
    if (c.node < 0 || c.node >= model.node_count() || c.parent < 0 ||
        model.nodes()[c.node].parent != c.parent) {
      *why = "corrective shape '" + c.name + "' is driven by no joint of the hand model";
      return false;
    }
    const float axis = Length(c.axis);
    if (!(std::fabs(axis - 1) < 1e-3f) || !(std::fabs(c.to - c.from) > 1e-4f) ||
        !std::isfinite(c.from) || !std::isfinite(c.to)) {
      *why = "corrective shape '" + c.name + "' has no unit axis or no range";
      return false;
    }
    for (size_t v = 0; v < n; ++v) {
      const Vec3 o = c.offsets[v], d = c.normal_offsets[v];
      if (!std::isfinite(o.x + o.y + o.z + d.x + d.y + d.z)) {
        *why = "corrective shape '" + c.name + "' moves vertex " + std::to_string(v) +
               " by a number that is not finite";
        return false;
      }
    }
  }
  for (const auto& ji : skin.joint_indices) {
    for (uint8_t j : ji) {
      if (j >= skin.joint_count()) {
        *why = "a vertex of the skin is bound to joint " + std::to_string(j) + " of " +
               std::to_string(skin.joint_count());
        return false;
      }
    }
  }
  return true;
}

std::vector<int> TintNodes(const Skin& skin) {
  std::vector<int> nodes(skin.joints.size(), -1);
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const SkinJoint& joint = skin.joints[j];
    nodes[j] = joint.node >= 0 ? joint.node : joint.parent >= 0 ? nodes[joint.parent] : -1;
  }
  return nodes;
}

void PoseSkinJoints(const Skin& skin, const Transform* rest, const Transform* pose,
                    Transform* transforms) {
  // First each joint's placement at the pose, then times its inverse bind.
  for (int j = 0; j < skin.joint_count(); ++j) {
    const SkinJoint& joint = skin.joints[j];
    if (joint.node < 0) {
      transforms[j] = joint.parent < 0 ? joint.bind
                                       : transforms[joint.parent] *
                                             (Inverse(skin.joints[joint.parent].bind) * joint.bind);
      continue;
    }
    const Transform& now = pose[joint.node];
    const Transform turn = RotationOf(now) * Transposed(rest[joint.node]);
    Transform placed = turn * RotationOf(joint.bind) * joint.correction;
    if (joint.parent >= 0) {
      placed.t = transforms[joint.parent].Apply(
          Inverse(skin.joints[joint.parent].bind).Apply(joint.bind.t));
    } else {
      placed.t = now.Apply(Inverse(rest[joint.node]).Apply(joint.bind.t));
    }
    transforms[j] = placed;
  }
  for (int j = 0; j < skin.joint_count(); ++j) {
    transforms[j] = transforms[j] * Inverse(skin.joints[j].bind);
  }
}

void CorrectiveAmounts(const Skin& skin, const Transform* rest, const Transform* pose,
                       float* amounts) {
  for (size_t c = 0; c < skin.correctives.size(); ++c) {
    const SkinCorrective& k = skin.correctives[c];
    // The node's turn from rest relative to its parent, in its rest frame
    // (local(rest)^T * local(pose)), and how far it swings the node's long
    // axis (y) about `axis`: for axis x, toward the palm (+z). Of the
    // thumb's CMC (rotate -z, x, y) or the wrist (-z, x) that is exactly
    // the flexion DOF, whatever the others.
    const Transform local_rest = Transposed(rest[k.parent]) * RotationOf(rest[k.node]);
    const Transform local_pose = Transposed(pose[k.parent]) * RotationOf(pose[k.node]);
    const Transform turn = Transposed(local_rest) * local_pose;
    const float sine = Dot(turn.y, Cross(k.axis, Vec3{0, 1, 0}));
    const float swing = std::asin(sine < -1 ? -1 : sine > 1 ? 1 : sine);
    const float share = (swing - k.from) / (k.to - k.from);
    amounts[c] = share < 0 ? 0 : share > 1 ? 1 : share;
  }
}

void SkinVerticesAt(const Skin& skin, const Transform* rest, const Transform* pose,
                    std::vector<Vec3>* positions, std::vector<Vec3>* normals) {
  std::vector<Transform> transforms(skin.joint_count());
  PoseSkinJoints(skin, rest, pose, transforms.data());
  float amounts[kMaxSkinCorrectives] = {};
  CorrectiveAmounts(skin, rest, pose, amounts);
  SkinVertices(skin, transforms.data(), amounts, positions, normals);
}

void SkinVertices(const Skin& skin, const Transform* transforms, const float* amounts,
                  std::vector<Vec3>* positions, std::vector<Vec3>* normals) {
  const int n = skin.vertex_count();
  positions->resize(n);
  if (normals != nullptr) normals->resize(n);
  for (int v = 0; v < n; ++v) {
    // The bind pose with the corrective shapes the pose takes.
    Vec3 position = skin.mesh.positions[v], normal = skin.mesh.normals[v];
    bool corrected = false;
    for (size_t c = 0; amounts != nullptr && c < skin.correctives.size(); ++c) {
      if (amounts[c] <= 0) continue;
      position = position + skin.correctives[c].offsets[v] * amounts[c];
      normal = normal + skin.correctives[c].normal_offsets[v] * amounts[c];
      corrected = true;
    }
    if (corrected) {
      const float length = Length(normal);
      if (length > 0) normal = normal * (1 / length);
    }
    DualQuaternion blend{{0, 0, 0, 0}, {0, 0, 0, 0}};
    const float* first = nullptr;
    DualQuaternion dq0;
    for (int k = 0; k < kMaxSkinInfluences; ++k) {
      const float w = skin.weights[v][k];
      if (w <= 0) continue;
      DualQuaternion dq = ToDualQuaternion(transforms[skin.joint_indices[v][k]]);
      if (first == nullptr) {
        dq0 = dq;
        first = dq0.real;
      }
      const float dot = dq.real[0] * first[0] + dq.real[1] * first[1] + dq.real[2] * first[2] +
                        dq.real[3] * first[3];
      const float s = dot < 0 ? -w : w;
      for (int c = 0; c < 4; ++c) {
        blend.real[c] += s * dq.real[c];
        blend.dual[c] += s * dq.dual[c];
      }
    }
    const float len = std::sqrt(blend.real[0] * blend.real[0] + blend.real[1] * blend.real[1] +
                                blend.real[2] * blend.real[2] + blend.real[3] * blend.real[3]);
    if (len <= 0) {
      (*positions)[v] = position;
      if (normals != nullptr) (*normals)[v] = normal;
      continue;
    }
    for (int c = 0; c < 4; ++c) {
      blend.real[c] /= len;
      blend.dual[c] /= len;
    }
    // Translation: 2 * d * conj(r).
    const float conj[4] = {blend.real[0], -blend.real[1], -blend.real[2], -blend.real[3]};
    float t[4];
    QuatMul(blend.dual, conj, t);
    const Vec3 translation{2 * t[1], 2 * t[2], 2 * t[3]};
    (*positions)[v] = RotateByQuat(blend.real, position) + translation;
    if (normals != nullptr) (*normals)[v] = RotateByQuat(blend.real, normal);
  }
}

Skin SkinFromSegments(const HandModel& model, const std::vector<Mesh>& meshes,
                      const Transform* rest) {
  Skin skin;
  for (int i = 0; i < model.node_count(); ++i) {
    const HandNode& node = model.nodes()[i];
    skin.joints.push_back({node.name, node.parent, rest[i], i, Transform{}});
    if (i >= static_cast<int>(meshes.size())) continue;
    const Mesh& mesh = meshes[i];
    const uint32_t base = static_cast<uint32_t>(skin.mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      skin.mesh.positions.push_back(rest[i].Apply(mesh.positions[v]));
      skin.mesh.normals.push_back(rest[i].Rotate(mesh.normals[v]));
      skin.joint_indices.push_back({static_cast<uint8_t>(i), 0, 0, 0});
      skin.weights.push_back({1, 0, 0, 0});
    }
    for (uint32_t index : mesh.indices) skin.mesh.indices.push_back(base + index);
  }
  return skin;
}

}  // namespace dactyl
