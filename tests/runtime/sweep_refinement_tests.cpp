// SPDX-License-Identifier: MIT
// The eighths' refinement decisions, four a vector, against the rule they
// implement written out eighth by eighth.
#include "sweep_refinement.h"

#include <random>

#include <gtest/gtest.h>

namespace dactyl::internal {
namespace {

// An eighth is refined when the bound clears neither it nor its quarter
// nor its half (the whole path is known not to be cleared), and an eighth
// is long enough to hide more than kMaxHiddenPenetration.
unsigned ReferenceRefinedEighths(const float g[9], float speed, float tolerance) {
  unsigned bits = 0;
  for (int k = 0; k < 8; ++k) {
    const int quarter = k & ~1, half = k & ~3;
    const bool refined = NeedsRefinement(g[k], g[k + 1], 0.125f, speed, tolerance) &&
                         BoundDips(g[quarter], g[quarter + 2], 0.25f, speed, tolerance) &&
                         BoundDips(g[half], g[half + 4], 0.5f, speed, tolerance);
    bits |= static_cast<unsigned>(refined) << k;
  }
  return bits;
}

TEST(SweepRefinementTest, TheVectorDecisionsAreTheRuleEighthByEighth) {
  std::mt19937 rng(11);
  // Separations and speeds around the thresholds, so that every eighth,
  // quarter and half is cleared in some cases and not in others.
  std::uniform_real_distribution<float> separation(-0.002f, 0.03f), speed(0.f, 0.4f);
  int refined = 0, cleared = 0, mixed = 0;
  for (int n = 0; n < 200000; ++n) {
    float g[9];
    for (float& v : g) v = separation(rng);
    const float v = speed(rng);
    const float tolerance = n % 2 == 0 ? 0.001f : 0.f;
    // inner[7] is read by the vector loads but not ours: it holds garbage.
    const float inner[8] = {g[1], g[2], g[3], g[4], g[5], g[6], g[7], -1e9f};
    const unsigned got = RefinedEighths(inner, g[0], g[8], v, tolerance);
    const unsigned want = ReferenceRefinedEighths(g, v, tolerance);
    ASSERT_EQ(got, want) << "case " << n << " speed " << v;
    refined += want == 0xff;
    cleared += want == 0;
    mixed += want != 0 && want != 0xff;
  }
  // The cases reach all three outcomes, often (21,634 all refined, 58,561
  // none, 119,805 some).
  EXPECT_GT(refined, 1000);
  EXPECT_GT(cleared, 1000);
  EXPECT_GT(mixed, 10000);
}

}  // namespace
}  // namespace dactyl::internal
