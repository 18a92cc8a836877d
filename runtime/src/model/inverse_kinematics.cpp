// SPDX-License-Identifier: MIT
#include "dactyl/model/inverse_kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"

namespace dactyl {
namespace {

constexpr int kMaxIkDofs = 8;
constexpr float kDelta = 0.05f;  // Degrees, for the Jacobian.
constexpr float kRad = 0.0174532925f;

Vec3 PointAt(const HandModel& model, const Phase& pose, const IkGoal& goal, Transform* nodes) {
  ComputeForwardKinematics(model, pose, nodes, model.node_count());
  return nodes[goal.node].Apply(goal.local);
}

// Solves the n x n system (n <= kMaxIkDofs) a x = b by Gaussian
// elimination with partial pivoting; false when singular.
bool Solve(std::array<double, kMaxIkDofs * kMaxIkDofs> a, std::array<double, kMaxIkDofs> b, int n,
           std::array<double, kMaxIkDofs>* x) {
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r) {
      if (std::fabs(a[r * n + c]) > std::fabs(a[pivot * n + c])) pivot = r;
    }
    if (std::fabs(a[pivot * n + c]) < 1e-18) return false;
    for (int k = 0; k < n; ++k) std::swap(a[c * n + k], a[pivot * n + k]);
    std::swap(b[c], b[pivot]);
    for (int r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      for (int k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < n; ++k) s -= a[r * n + k] * (*x)[k];
    (*x)[r] = s / a[r * n + r];
  }
  return true;
}

}  // namespace

std::vector<int> IkDofs(const HandModel& model, int node, bool with_wrist) {
  const int palm = model.FindNode("palm");
  std::vector<int> dofs;
  auto add = [&](int n) {
    for (const Channel& c : model.nodes()[n].channels) {
      if (GetDofInfo(c.dof).unit != DofUnit::kDegrees) continue;  // The hand's place.
      if (std::find(dofs.begin(), dofs.end(), c.dof) == dofs.end()) dofs.push_back(c.dof);
    }
  };
  bool below_palm = false;  // The forearm above it is not posed this way.
  for (int n = node; n >= 0; n = model.nodes()[n].parent) below_palm |= n == palm;
  if (!below_palm) return dofs;
  for (int n = node; n >= 0; n = model.nodes()[n].parent) {
    if (n == palm) {
      if (with_wrist || node == palm) add(n);  // The wrist, not the forearm's turn.
      break;
    }
    add(n);
  }
  std::sort(dofs.begin(), dofs.end());
  if (dofs.size() > kMaxIkDofs) dofs.resize(kMaxIkDofs);
  return dofs;
}

float SolveIk(const HandModel& model, const IkGoal& goal, const std::vector<int>& dofs, Phase* pose,
              int iterations) {
  std::array<Transform, kMaxNodes> nodes;
  const int n = std::min(static_cast<int>(dofs.size()), kMaxIkDofs);
  Vec3 at = PointAt(model, *pose, goal, nodes.data());
  auto distance = [&](Vec3 p) {
    const Vec3 d = goal.target - p;
    return std::sqrt(Dot(d, d));
  };
  float left = distance(at);
  // Damping: a step is never longer than the target's distance allows
  // (lambda in metres: about a millimetre's worth of hesitation).
  constexpr double kLambda = 0.004;
  for (int it = 0; it < iterations && left > 1e-5f && n > 0; ++it) {
    // J (3 x n): metres per radian of each DOF, by a forward difference
    // (inward at an upper limit).
    std::array<Vec3, kMaxIkDofs> jac;
    for (int j = 0; j < n; ++j) {
      const DofInfo& info = GetDofInfo(dofs[j]);
      Phase moved = *pose;
      const float h = moved[dofs[j]] + kDelta > info.max ? -kDelta : kDelta;
      moved[dofs[j]] += h;
      jac[j] = (PointAt(model, moved, goal, nodes.data()) - at) * (1 / (h * kRad));
    }
    // (J^T J + lambda^2 I) dq = J^T e.
    const Vec3 e = goal.target - at;
    std::array<double, kMaxIkDofs * kMaxIkDofs> a{};
    std::array<double, kMaxIkDofs> b{}, dq{};
    for (int p = 0; p < n; ++p) {
      b[p] = Dot(jac[p], e);
      for (int q = 0; q < n; ++q) a[p * n + q] = Dot(jac[p], jac[q]);
      a[p * n + p] += kLambda * kLambda;
    }
    if (!Solve(a, b, n, &dq)) break;
    Phase next = *pose;
    for (int j = 0; j < n; ++j) {
      const DofInfo& info = GetDofInfo(dofs[j]);
      next[dofs[j]] =
          std::clamp(next[dofs[j]] + static_cast<float>(dq[j] / kRad), info.min, info.max);
    }
    const Vec3 next_at = PointAt(model, next, goal, nodes.data());
    const float next_left = distance(next_at);
    if (!(next_left < left - 1e-7f)) break;  // No better: stay (no jitter).
    *pose = next;
    at = next_at;
    left = next_left;
  }
  return left;
}

}  // namespace dactyl
