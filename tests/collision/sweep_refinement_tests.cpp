// SPDX-License-Identifier: MIT
// The eighths' refinement decisions, four a vector, against the rule they
// implement written out eighth by eighth; the least separation the speed
// and curvature bounds together allow, against their envelopes.
#include "sweep_refinement.h"

#include <cmath>
#include <cstdio>
#include <limits>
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
    // The copy other processors build (cpu_dispatch.h) decides the same.
    ASSERT_EQ(RefinedEighthsPortable(inner, g[0], g[8], v, tolerance), want) << "case " << n;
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

// LeastSeparation against what the two bounds allow, point by point: a
// separation with ends g0, g1 on an interval h long stays above both the
// speed bound's envelope max(g0 - V u, g1 - V (h - u)) and the curvature
// bound's chord less K u (h - u) / 2 (K = V^2 / delta + A), so above the
// larger of the two at each u. The least claimed must not exceed the least
// of that over u (sampled at 2,001 points), and the depth claimed hidden
// below the lesser sample must reach as deep.
TEST(SweepRefinementTest, TheLeastSeparationIsWhatBothBoundsAllow) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> separation(-0.002f, 0.03f), speed(0.f, 0.4f),
      accel(0.f, 6.f), radii(0.005f, 0.03f), length(0.002f, 0.5f);
  int curvature_wins = 0;
  for (int n = 0; n < 20000; ++n) {
    const float g0 = separation(rng), g1 = separation(rng), v = speed(rng), a = accel(rng),
                r = radii(rng), h = length(rng);
    float hidden;
    const float least = LeastSeparation(g0, g1, h, v, a, r, &hidden);
    const float dip = CurvatureDip(g0, g1, h, v, a, r);
    const float k = dip / (h * h * 0.125f);  // Infinite without a curvature bound.
    float allowed = std::numeric_limits<float>::infinity();
    for (int i = 0; i <= 2000; ++i) {
      const float u = h * static_cast<float>(i) / 2000;
      const float lipschitz = std::max(g0 - v * u, g1 - v * (h - u));
      const float curvature =
          std::isfinite(k) ? g0 + (g1 - g0) * (u / h) - k * u * (h - u) * 0.5f : lipschitz;
      allowed = std::min(allowed, std::max(lipschitz, curvature));
    }
    ASSERT_LE(least, allowed + 1e-6f) << "case " << n;
    ASSERT_GE(hidden, std::min(g0, g1) - allowed - 1e-6f) << "case " << n;
    curvature_wins += std::min(g0, g1) - dip > 0.5f * (g0 + g1 - h * v) + 1e-4f;
  }
  EXPECT_GT(curvature_wins, 1000);  // 1,631: the curvature bound is the better one.
}

}  // namespace
}  // namespace dactyl::internal
