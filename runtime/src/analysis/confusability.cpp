// SPDX-License-Identifier: MIT
#include "dactyl/analysis/confusability.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "dactyl/model/hand_landmarks.h"

namespace dactyl {
namespace {

constexpr float kStep = 1;  // Degrees (or cm) for the gradient.

// The landmarks of `pose` as the viewer sees them: x and y.
struct Projected {
  std::array<float, kLandmarkCount> x, y;
};

class Projector {
 public:
  explicit Projector(const HandModel& model) : model_(model), nodes_(model.node_count()) {
    std::string error;
    ok_ = map_.Init(model, &error);
  }
  bool ok() const { return ok_; }
  Projected Of(const Phase& pose) {
    const Landmarks l = map_.Of(model_, pose, &nodes_);
    Projected p;
    for (int i = 0; i < kLandmarkCount; ++i) {
      p.x[i] = l[i].x;
      p.y[i] = l[i].y;
    }
    return p;
  }

 private:
  const HandModel& model_;
  LandmarkMap map_;
  std::vector<Transform> nodes_;
  bool ok_ = false;
};

float Distance(const Projected& a, const Projected& b) {
  float sum = 0;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const float dx = a.x[i] - b.x[i], dy = a.y[i] - b.y[i];
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum / kLandmarkCount);
}

}  // namespace

bool LooksAlike(const LetterLikeness& l) {
  return l.distance <= kAlikeDistance ||
         (l.distance <= kAlikeWithOverlap && l.overlap >= kAlikeOverlap);
}

std::vector<LetterLikeness> CompareHolds(const Alphabet& alphabet, const HandModel& model) {
  Projector project(model);
  std::vector<LetterLikeness> out;
  if (!project.ok()) return out;
  const int n = static_cast<int>(alphabet.letters.size());
  std::vector<Projected> holds(n);
  for (int i = 0; i < n; ++i) {
    if (alphabet.letters[i].loaded) holds[i] = project.Of(alphabet.letters[i].gesture.Hold());
  }
  for (int a = 0; a < n; ++a) {
    if (!alphabet.letters[a].loaded) continue;
    for (int b = a + 1; b < n; ++b) {
      if (!alphabet.letters[b].loaded) continue;
      LetterLikeness l;
      l.a = a;
      l.b = b;
      l.distance = Distance(holds[a], holds[b]);
      out.push_back(l);
    }
  }
  std::sort(out.begin(), out.end(), [](const LetterLikeness& x, const LetterLikeness& y) {
    return x.distance != y.distance ? x.distance < y.distance
                                    : std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
  });
  // The separating DOFs: a central difference of the distance for each DOF
  // of a's hold, inside the limits.
  for (LetterLikeness& l : out) {
    const Phase& hold = alphabet.letters[l.a].gesture.Hold();
    std::array<std::pair<float, int>, kDofCount> slopes;
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      // Moving the whole hand is no change of handshape.
      if (info.unit != DofUnit::kDegrees) {
        slopes[d] = {0.f, d};
        continue;
      }
      Phase up = hold, down = hold;
      up[d] = std::min(hold[d] + kStep, info.max);
      down[d] = std::max(hold[d] - kStep, info.min);
      const float span = up[d] - down[d];
      const float slope =
          span > 0
              ? (Distance(project.Of(up), holds[l.b]) - Distance(project.Of(down), holds[l.b])) /
                    span
              : 0.f;
      slopes[d] = {slope, d};
    }
    std::sort(slopes.begin(), slopes.end(),
              [](const auto& x, const auto& y) { return std::fabs(x.first) > std::fabs(y.first); });
    for (int k = 0; k < 3; ++k) {
      l.separating[k] = slopes[k].second;
      l.direction[k] = slopes[k].first >= 0 ? 1 : -1;
    }
  }
  return out;
}

}  // namespace dactyl
