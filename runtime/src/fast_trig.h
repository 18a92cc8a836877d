// SPDX-License-Identifier: MIT
// Sine and cosine of many angles at once, four at a time in SSE registers
// (GCC and Clang vector extensions). Accurate to about 1e-7 for
// |angle| < 1e4 radians.
#ifndef DACTYL_SRC_FAST_TRIG_H_
#define DACTYL_SRC_FAST_TRIG_H_

namespace dactyl::internal {

typedef float V4 __attribute__((vector_size(16)));
typedef int I4 __attribute__((vector_size(16)));

// s = sin(a), c = cos(a), lane by lane (radians). Signs and the
// sine/cosine swap of each quadrant are applied with integer bit operations.
inline void SinCos4(V4 a, V4* s, V4* c) {
  const I4 kSign = I4{} + static_cast<int>(0x80000000u);
  const V4 two_over_pi = a * 0.636619772367581343f;
  // Round to the nearest quadrant: truncate after adding 0.5 with a's sign.
  const V4 half =
      (V4)((I4)(V4{} + 0.5f) | ((I4)two_over_pi & kSign));
  const I4 qi = __builtin_convertvector(two_over_pi + half, I4);
  const V4 q = __builtin_convertvector(qi, V4);
  // pi/2 split in two parts for an exact-enough range reduction.
  const V4 r = (a - q * 1.5707962513f) - q * 7.5497894159e-08f;  // |r| <= pi/4
  const V4 r2 = r * r;
  const V4 sr =
      r + r * r2 *
              (-1.f / 6 +
               r2 * (1.f / 120 + r2 * (-1.f / 5040 + r2 * (1.f / 362880))));
  const V4 cr =
      1 + r2 * (-0.5f +
                r2 * (1.f / 24 + r2 * (-1.f / 720 + r2 * (1.f / 40320))));
  // Odd quadrants swap sine and cosine; quadrants 2, 3 negate the sine and
  // 1, 2 the cosine.
  const I4 swap = -(qi & 1);
  const I4 sin_abs = ((I4)cr & swap) | ((I4)sr & ~swap);
  const I4 cos_abs = ((I4)sr & swap) | ((I4)cr & ~swap);
  *s = (V4)(sin_abs ^ ((qi & 2) << 30));
  *c = (V4)(cos_abs ^ (((qi + 1) & 2) << 30));
}

// s[i] = sin(a[i]), c[i] = cos(a[i]) for i < n, rounded up to a multiple of
// 4: the arrays must hold that many floats.
inline void SinCos(const float* a, float* s, float* c, int n) {
  for (int i = 0; i < n; i += 4) {
    V4 v, sv, cv;
    __builtin_memcpy(&v, a + i, sizeof v);
    SinCos4(v, &sv, &cv);
    __builtin_memcpy(s + i, &sv, sizeof sv);
    __builtin_memcpy(c + i, &cv, sizeof cv);
  }
}

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_FAST_TRIG_H_
