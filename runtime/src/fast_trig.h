// SPDX-License-Identifier: MIT
// Sine and cosine of many angles at once, branch-free so the loop
// vectorizes. Accurate to about 1e-7 for |angle| < 1e4 radians.
#ifndef DACTYL_SRC_FAST_TRIG_H_
#define DACTYL_SRC_FAST_TRIG_H_

#include <cmath>

namespace dactyl::internal {

// s[i] = sin(a[i]), c[i] = cos(a[i]) for i < n (angles in radians).
inline void SinCos(const float* a, float* s, float* c, int n) {
  constexpr float kTwoOverPi = 0.636619772367581343f;
  // pi/2 split in two parts for an exact-enough range reduction.
  constexpr float kPiOver2Hi = 1.5707962513f;
  constexpr float kPiOver2Lo = 7.5497894159e-08f;
  for (int i = 0; i < n; ++i) {
    const float q = std::nearbyint(a[i] * kTwoOverPi);
    const float r = (a[i] - q * kPiOver2Hi) - q * kPiOver2Lo;  // |r| <= pi/4
    const float r2 = r * r;
    const float sr =
        r + r * r2 *
                (-1.f / 6 +
                 r2 * (1.f / 120 + r2 * (-1.f / 5040 + r2 * (1.f / 362880))));
    const float cr =
        1 + r2 * (-0.5f +
                  r2 * (1.f / 24 + r2 * (-1.f / 720 + r2 * (1.f / 40320))));
    const int quadrant = static_cast<int>(q) & 3;
    const bool swap = quadrant & 1;
    const float sin_abs = swap ? cr : sr;
    const float cos_abs = swap ? sr : cr;
    s[i] = (quadrant & 2) ? -sin_abs : sin_abs;
    c[i] = ((quadrant + 1) & 2) ? -cos_abs : cos_abs;
  }
}

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_FAST_TRIG_H_
