// SPDX-License-Identifier: MIT
#include "random_poses.h"

#include <random>

#include "dactyl/model/dof.h"

namespace dactyl::testing {

std::vector<Phase> RandomPoses(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Phase> poses(count);
  for (Phase& p : poses) {
    for (int d = 0; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      p[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
    }
  }
  return poses;
}

PoseBatch BatchOf(const std::vector<Phase>& poses) {
  PoseBatch batch;
  batch.Resize(static_cast<int>(poses.size()));
  for (size_t i = 0; i < poses.size(); ++i) batch.Set(static_cast<int>(i), poses[i]);
  return batch;
}

PoseBatch BatchAlong(const Phase& a, const Phase& b, int count) {
  PoseBatch batch;
  batch.Resize(count);
  for (int i = 0; i < count; ++i) {
    batch.SetLerp(i, a, b, count > 1 ? static_cast<float>(i) / (count - 1) : 0.f);
  }
  return batch;
}

}  // namespace dactyl::testing
