// SPDX-License-Identifier: MIT
#include "dactyl/model/pose_fit.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "dactyl/model/dof.h"

namespace dactyl {
namespace {

constexpr int kMaxIterations = 60;
constexpr float kStep = 0.25f;  // Degrees, for the numeric Jacobian.

// Every DOF the fit moves: all but the hand's place.
std::vector<int> FreeDofs() {
  std::vector<int> dofs;
  for (int i = 0; i < kDofCount; ++i) {
    if (GetDofInfo(i).unit == DofUnit::kDegrees) dofs.push_back(i);
  }
  return dofs;
}

class Fitter {
 public:
  Fitter(const HandModel& model, const LandmarkMap& map, const Landmarks& observed)
      : model_(model), map_(map), observed_(observed), nodes_(model.node_count()) {}

  Landmarks LandmarksOf(const Phase& pose) { return map_.Of(model_, pose, &nodes_); }

  // The best scale and shift of the observed landmarks onto `model`
  // (least squares), and the summed squared distance left.
  float Align(const Landmarks& model, float* scale, Vec3* shift) const {
    Vec3 mo{}, mm{};
    for (int i = 0; i < kLandmarkCount; ++i) {
      mo = mo + observed_[i];
      mm = mm + model[i];
    }
    mo = mo * (1.f / kLandmarkCount);
    mm = mm * (1.f / kLandmarkCount);
    double num = 0, den = 0;
    for (int i = 0; i < kLandmarkCount; ++i) {
      const Vec3 o = observed_[i] - mo, m = model[i] - mm;
      num += Dot(o, m);
      den += Dot(o, o);
    }
    *scale = den > 0 ? static_cast<float>(std::max(num / den, 1e-6)) : 1.f;
    *shift = mm - mo * *scale;
    float cost = 0;
    for (int i = 0; i < kLandmarkCount; ++i) {
      const Vec3 d = model[i] - (observed_[i] * *scale + *shift);
      cost += Dot(d, d);
    }
    return cost;
  }

  float Cost(const Phase& pose) {
    float scale;
    Vec3 shift;
    return Align(LandmarksOf(pose), &scale, &shift);
  }

  // Levenberg–Marquardt from `pose`; returns the cost reached.
  float Solve(Phase* pose, int* iterations) {
    const std::vector<int> dofs = FreeDofs();
    const int n = static_cast<int>(dofs.size());
    constexpr int m = 3 * kLandmarkCount;
    std::vector<float> jac(static_cast<size_t>(m) * n), r(m);
    std::vector<double> a(static_cast<size_t>(n) * n), g(n), step(n);
    float lambda = 1e-3f;
    float cost = Cost(*pose);
    for (*iterations = 0; *iterations < kMaxIterations; ++*iterations) {
      float scale;
      Vec3 shift;
      const Landmarks here = LandmarksOf(*pose);
      Align(here, &scale, &shift);
      for (int i = 0; i < kLandmarkCount; ++i) {
        const Vec3 d = here[i] - (observed_[i] * scale + shift);
        r[3 * i] = d.x;
        r[3 * i + 1] = d.y;
        r[3 * i + 2] = d.z;
      }
      for (int j = 0; j < n; ++j) {
        Phase moved = *pose;
        const DofInfo& info = GetDofInfo(dofs[j]);
        // A step inward at the upper limit keeps the difference honest.
        const float h = moved[dofs[j]] + kStep > info.max ? -kStep : kStep;
        moved[dofs[j]] += h;
        const Landmarks there = LandmarksOf(moved);
        for (int i = 0; i < kLandmarkCount; ++i) {
          const Vec3 d = (there[i] - here[i]) * (1 / h);
          jac[(3 * i) * n + j] = d.x;
          jac[(3 * i + 1) * n + j] = d.y;
          jac[(3 * i + 2) * n + j] = d.z;
        }
      }
      for (int p = 0; p < n; ++p) {
        g[p] = 0;
        for (int k = 0; k < m; ++k) g[p] += static_cast<double>(jac[k * n + p]) * r[k];
        for (int q = 0; q < n; ++q) {
          double s = 0;
          for (int k = 0; k < m; ++k) s += static_cast<double>(jac[k * n + p]) * jac[k * n + q];
          a[p * n + q] = s;
        }
      }
      bool improved = false;
      for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
        std::vector<double> damped = a;
        for (int p = 0; p < n; ++p) damped[p * n + p] += lambda * (a[p * n + p] + 1e-9);
        if (!SolveSymmetric(damped, g, n, &step)) break;
        Phase tried = *pose;
        for (int p = 0; p < n; ++p) {
          const DofInfo& info = GetDofInfo(dofs[p]);
          tried[dofs[p]] =
              std::clamp(tried[dofs[p]] - static_cast<float>(step[p]), info.min, info.max);
        }
        const float tried_cost = Cost(tried);
        if (tried_cost < cost) {
          improved = true;
          const float gain = cost - tried_cost;
          *pose = tried;
          cost = tried_cost;
          lambda = std::max(lambda / 3, 1e-7f);
          if (gain < 1e-12f + 1e-6f * cost) return cost;  // Converged.
        } else {
          lambda *= 4;
        }
      }
      if (!improved) break;
    }
    return cost;
  }

 private:
  // Solves the n x n system a x = b (a symmetric, positive definite after
  // damping) by Cholesky; false when it is not.
  static bool SolveSymmetric(std::vector<double> a, const std::vector<double>& b, int n,
                             std::vector<double>* x) {
    for (int j = 0; j < n; ++j) {
      double d = a[j * n + j];
      for (int k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
      if (!(d > 0)) return false;
      a[j * n + j] = std::sqrt(d);
      for (int i = j + 1; i < n; ++i) {
        double s = a[i * n + j];
        for (int k = 0; k < j; ++k) s -= a[i * n + k] * a[j * n + k];
        a[i * n + j] = s / a[j * n + j];
      }
    }
    std::vector<double>& y = *x;
    y.assign(n, 0);
    for (int i = 0; i < n; ++i) {
      double s = b[i];
      for (int k = 0; k < i; ++k) s -= a[i * n + k] * y[k];
      y[i] = s / a[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = y[i];
      for (int k = i + 1; k < n; ++k) s -= a[k * n + i] * y[k];
      y[i] = s / a[i * n + i];
    }
    return true;
  }

  const HandModel& model_;
  const LandmarkMap& map_;
  const Landmarks& observed_;
  std::vector<Transform> nodes_;
};

}  // namespace

PoseFit FitPose(const HandModel& model, const LandmarkMap& map, const Landmarks& observed) {
  Fitter fitter(model, map, observed);
  PoseFit best;
  float best_cost = INFINITY;
  // A few starting orientations of the forearm and the wrist: the fit is
  // local, and the palm may face anywhere.
  for (const float hand_y : {0.f, -60.f, 60.f}) {
    for (const float wrist_x : {0.f, -45.f, 45.f}) {
      Phase pose;
      pose[Dof::kHandY] = hand_y;
      pose[Dof::kWristX] = wrist_x;
      int iterations = 0;
      const float cost = fitter.Solve(&pose, &iterations);
      if (cost < best_cost) {
        best_cost = cost;
        best.pose = pose;
        best.iterations = iterations;
      }
    }
  }
  // Then each chain again from a few other bends, the rest as fitted: a
  // digit can settle folded the wrong way round another's landmarks.
  for (const std::string_view digit : {"Thumb", "Index", "Middle", "Ring", "Pinky"}) {
    for (const float at : {0.2f, 0.5f, 0.8f}) {
      Phase pose = best.pose;
      for (int i = 0; i < kDofCount; ++i) {
        const DofInfo& info = GetDofInfo(i);
        if (info.group == digit) pose[i] = info.min + (info.max - info.min) * at;
      }
      int iterations = 0;
      const float cost = fitter.Solve(&pose, &iterations);
      if (cost < best_cost) {
        best_cost = cost;
        best.pose = pose;
        best.iterations += iterations;
      }
    }
  }
  const Landmarks fitted = fitter.LandmarksOf(best.pose);
  fitter.Align(fitted, &best.scale, &best.shift);
  float sum = 0;
  for (int i = 0; i < kLandmarkCount; ++i) {
    best.residual[i] = Length(fitted[i] - (observed[i] * best.scale + best.shift));
    sum += best.residual[i] * best.residual[i];
  }
  best.rms = std::sqrt(sum / kLandmarkCount);
  return best;
}

Phase FittedInto(const PoseFit& fit, const Phase& phase) {
  Phase out = fit.pose;
  out[Dof::kHandTx] = phase[Dof::kHandTx];
  out[Dof::kHandTy] = phase[Dof::kHandTy];
  return out;
}

}  // namespace dactyl
