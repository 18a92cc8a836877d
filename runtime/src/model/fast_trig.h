// SPDX-License-Identifier: MIT
// Sine and cosine of many angles at once, four or eight at a time in vector
// registers (GCC and Clang vector extensions). Accurate to about 1e-7 for
// |angle| < 1e4 radians.
#ifndef DACTYL_SRC_MODEL_FAST_TRIG_H_
#define DACTYL_SRC_MODEL_FAST_TRIG_H_

namespace dactyl::internal {

typedef float V4 __attribute__((vector_size(16)));
typedef int I4 __attribute__((vector_size(16)));

typedef float V8 __attribute__((vector_size(32)));
typedef int I8 __attribute__((vector_size(32)));

// s = sin(a), c = cos(a), lane by lane (radians), for a float vector V and
// the int vector I of its width. Signs and the sine/cosine swap of each
// quadrant are applied with integer bit operations.
template <typename V, typename I>
__attribute__((always_inline)) inline void SinCosLanes(V a, V* s, V* c) {
  const I kSign = I{} + static_cast<int>(0x80000000u);
  const V two_over_pi = a * 0.636619772367581343f;
  // Round to the nearest quadrant: truncate after adding 0.5 with a's sign.
  const V half = (V)((I)(V{} + 0.5f) | ((I)two_over_pi & kSign));
  const I qi = __builtin_convertvector(two_over_pi + half, I);
  const V q = __builtin_convertvector(qi, V);
  // pi/2 split in two parts for an exact-enough range reduction.
  const V r = (a - q * 1.5707962513f) - q * 7.5497894159e-08f;  // |r| <= pi/4
  const V r2 = r * r;
  const V sr =
      r + r * r2 * (-1.f / 6 + r2 * (1.f / 120 + r2 * (-1.f / 5040 + r2 * (1.f / 362880))));
  const V cr = 1 + r2 * (-0.5f + r2 * (1.f / 24 + r2 * (-1.f / 720 + r2 * (1.f / 40320))));
  // Odd quadrants swap sine and cosine; quadrants 2, 3 negate the sine and
  // 1, 2 the cosine.
  const I swap = -(qi & 1);
  const I sin_abs = ((I)cr & swap) | ((I)sr & ~swap);
  const I cos_abs = ((I)sr & swap) | ((I)cr & ~swap);
  *s = (V)(sin_abs ^ ((qi & 2) << 30));
  *c = (V)(cos_abs ^ (((qi + 1) & 2) << 30));
}

// The same for |a| <= pi only, in fewer steps: near-minimax polynomials of
// the half angle h (|h| <= pi/2; Chebyshev fits in h^2 made with mpmath's
// chebyfit: sin to h^9, relative error 4.3e-9; cos to h^8, error 4.7e-8)
// and the double-angle formulas.
template <typename V>
__attribute__((always_inline)) inline void SinCosWithinPi(V a, V* s, V* c) {
  const V h = a * 0.5f;
  const V u = h * h;
  const V sh =
      h * (0.999999995699f +
           u * (-0.166666579478f +
                u * (0.00833305017067f + u * (-0.000198090174087f + u * 2.60510763533e-6f))));
  const V ch = 0.999999953028f +
               u * (-0.499999047778f +
                    u * (0.0416635731602f + u * (-0.00138536295362f + u * 2.315241666e-5f)));
  *s = 2 * sh * ch;
  *c = (ch - sh) * (ch + sh);
}

__attribute__((always_inline)) inline void SinCos4(V4 a, V4* s, V4* c) {
  SinCosLanes<V4, I4>(a, s, c);
}
__attribute__((always_inline)) inline void SinCos8(V8 a, V8* s, V8* c) {
  SinCosLanes<V8, I8>(a, s, c);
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

#endif  // DACTYL_SRC_MODEL_FAST_TRIG_H_
