// SPDX-License-Identifier: MIT
// The swept check's refinement decisions (transition_sweep.h): whether the
// bound between two samples still leaves an interval to halve, and which
// eighths of a path the first three levels leave to refine.
#ifndef DACTYL_COLLISION_SRC_SWEEP_REFINEMENT_H_
#define DACTYL_COLLISION_SRC_SWEEP_REFINEMENT_H_

#include <algorithm>
#include <limits>

#include "cpu_dispatch.h"
#include "transition_sweep.h"

namespace dactyl::internal {

// Whether the bound leaves an interval h long, with separations g0 and g1
// at its ends, to be halved: it could hide a contact deeper than
// `tolerance`, and one deeper than the samples' by kMaxHiddenPenetration.
// Its two halves: the bound dips below -tolerance somewhere in it, and the
// interval is long enough to hide more than kMaxHiddenPenetration.
inline bool BoundDips(float g0, float g1, float h, float speed, float tolerance) {
  return g0 + g1 < h * speed - 2 * tolerance;
}
inline bool CanHide(float h, float speed) { return h * speed > 2 * kMaxHiddenPenetration; }
inline bool NeedsRefinement(float g0, float g1, float h, float speed, float tolerance) {
  // Both tests always made (no branch to mispredict): & of their bits.
  return static_cast<int>(BoundDips(g0, g1, h, speed, tolerance)) &
         static_cast<int>(CanHide(h, speed));
}

// How far the separation can dip below the straight line between its
// samples on an interval h long, from its curvature (transition_sweep.h):
// K h^2 / 8 with K = speed^2 / delta + accel, delta a lower bound on the
// axis distance there (the speed bound's, plus the radii); infinite when
// that bound allows the axes to meet.
inline float CurvatureDip(float g0, float g1, float h, float speed, float accel, float radii) {
  const float delta = 0.5f * (g0 + g1 - h * speed) + radii;
  if (!(delta > 0)) return std::numeric_limits<float>::infinity();
  return (speed * speed / delta + accel) * (h * h * 0.125f);
}

// The least separation the speed and curvature bounds together allow on
// an interval h long (the better of the two), and in *hidden how far below
// the lesser sample that can be (the lesser of the two dips).
inline float LeastSeparation(float g0, float g1, float h, float speed, float accel, float radii,
                             float* hidden) {
  const float dip = CurvatureDip(g0, g1, h, speed, accel, radii);
  *hidden = std::min(0.5f * h * speed, dip);
  return std::max(0.5f * (g0 + g1 - h * speed), std::min(g0, g1) - dip);
}

// NeedsRefinement with the curvature bound as well.
inline bool NeedsRefinement(float g0, float g1, float h, float speed, float accel, float radii,
                            float tolerance) {
  float hidden;
  const float least = LeastSeparation(g0, g1, h, speed, accel, radii, &hidden);
  return static_cast<int>(least < -tolerance) & static_cast<int>(hidden > kMaxHiddenPenetration);
}

// Each bit of `quarters` (bit q for [q/4, (q+1)/4]) and `halves` spread
// over the eighths it covers.
inline unsigned CoveredEighths(unsigned eighths, unsigned quarters, unsigned halves) {
  static constexpr unsigned char kQuarters8[16] = {0x00, 0x03, 0x0c, 0x0f, 0x30, 0x33, 0x3c, 0x3f,
                                                   0xc0, 0xc3, 0xcc, 0xcf, 0xf0, 0xf3, 0xfc, 0xff};
  static constexpr unsigned char kHalves8[4] = {0x00, 0x0f, 0xf0, 0xff};
  return eighths & kQuarters8[quarters] & kHalves8[halves];
}

// Of the eighths of a path whose separations at k/8 are g0 (k = 0),
// inner[k - 1] (k = 1..7) and g8 (k = 8), those (bit k for [k/8, (k+1)/8])
// that the bound clears neither on their own nor within their quarter,
// half or the whole path; the whole path is known not to be cleared.
// CanHide for the shortest (longer ones can hide more). The portable
// version, one interval at a time; RefinedEighths is the same on x86-64 in
// SSE registers.
inline unsigned RefinedEighthsPortable(const float* inner, float g0, float g8, float speed,
                                       float tolerance) {
  if (!CanHide(0.125f, speed)) return 0;
  float g[9];
  g[0] = g0;
  for (int k = 1; k < 8; ++k) g[k] = inner[k - 1];
  g[8] = g8;
  unsigned eighths = 0, quarters = 0, halves = 0;
  for (int k = 0; k < 8; ++k) {
    eighths |= static_cast<unsigned>(BoundDips(g[k], g[k + 1], 0.125f, speed, tolerance)) << k;
  }
  for (int q = 0; q < 4; ++q) {
    quarters |= static_cast<unsigned>(BoundDips(g[2 * q], g[2 * q + 2], 0.25f, speed, tolerance))
                << q;
  }
  for (int h = 0; h < 2; ++h) {
    halves |= static_cast<unsigned>(BoundDips(g[4 * h], g[4 * h + 4], 0.5f, speed, tolerance)) << h;
  }
  return CoveredEighths(eighths, quarters, halves);
}

#if DACTYL_X86_64
// BoundDips for the eighths and quarters four a vector (built from `inner`
// in registers: read back from scalar stores they would stall), for the
// halves one by one.
inline unsigned RefinedEighths(const float* inner, float g0, float g8, float speed,
                               float tolerance) {
  if (!CanHide(0.125f, speed)) return 0;
  auto below = [&](__m128 sums, float h) {
    return static_cast<unsigned>(
        _mm_movemask_ps(_mm_cmplt_ps(sums, _mm_set1_ps(h * speed - 2 * tolerance))));
  };
  const __m128 g1_4 = _mm_loadu_ps(inner), g4_7 = _mm_loadu_ps(inner + 3);
  const __m128 g5_7 = _mm_loadu_ps(inner + 4);  // Its last lane is not ours.
  const __m128 g0_3 =
      _mm_move_ss(_mm_shuffle_ps(g1_4, g1_4, _MM_SHUFFLE(2, 1, 0, 0)), _mm_set_ss(g0));
  const __m128 g7_8 = _mm_shuffle_ps(g5_7, _mm_set_ss(g8), _MM_SHUFFLE(0, 0, 2, 2));
  const __m128 g5_8 = _mm_shuffle_ps(g5_7, g7_8, _MM_SHUFFLE(2, 0, 1, 0));
  const unsigned eighths =
      below(_mm_add_ps(g0_3, g1_4), 0.125f) | below(_mm_add_ps(g4_7, g5_8), 0.125f) << 4;
  // g[0, 2, 4, 6] + g[2, 4, 6, 8].
  const __m128 even = _mm_shuffle_ps(g0_3, g4_7, _MM_SHUFFLE(2, 0, 2, 0));
  const __m128 next = _mm_shuffle_ps(g1_4, g5_8, _MM_SHUFFLE(3, 1, 3, 1));
  const unsigned quarters = below(_mm_add_ps(even, next), 0.25f);
  const float g4 = inner[3];
  const unsigned halves =
      BoundDips(g0, g4, 0.5f, speed, tolerance) | BoundDips(g4, g8, 0.5f, speed, tolerance) << 1;
  return CoveredEighths(eighths, quarters, halves);
}
#else
inline unsigned RefinedEighths(const float* inner, float g0, float g8, float speed,
                               float tolerance) {
  return RefinedEighthsPortable(inner, g0, g8, speed, tolerance);
}
#endif

}  // namespace dactyl::internal

#endif  // DACTYL_COLLISION_SRC_SWEEP_REFINEMENT_H_
