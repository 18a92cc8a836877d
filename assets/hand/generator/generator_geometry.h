// SPDX-License-Identifier: MIT
// The small double-precision geometry both hand generators build with
// (millimetres): a point, its arithmetic, and two easing functions.
#ifndef DACTYL_ASSETS_HAND_GENERATOR_GENERATOR_GEOMETRY_H_
#define DACTYL_ASSETS_HAND_GENERATOR_GENERATOR_GEOMETRY_H_

#include <algorithm>
#include <cmath>

namespace dactyl::generator {

struct P3 {
  double x = 0, y = 0, z = 0;
};
inline P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline P3 operator-(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline P3 operator*(P3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double Dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline P3 Cross(P3 a, P3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double Length(P3 a) { return std::sqrt(Dot(a, a)); }
// a scaled to unit length; +y for the zero vector.
inline P3 Normalized(P3 a) {
  const double l = Length(a);
  return l > 0 ? a * (1 / l) : P3{0, 1, 0};
}

inline double Smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
inline double Lerp(double a, double b, double t) { return a + (b - a) * t; }

}  // namespace dactyl::generator

#endif  // DACTYL_ASSETS_HAND_GENERATOR_GENERATOR_GEOMETRY_H_
