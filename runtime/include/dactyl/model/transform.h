// SPDX-License-Identifier: MIT
// Small math types for the hand: a 3-vector and a rigid transform.
//
// Model space is right-handed, in metres: +x toward the viewer's right (the
// thumb side of the right hand at rest), +y up (the fingers at rest), +z
// toward the viewer (the palm's normal at rest).
#ifndef DACTYL_MODEL_TRANSFORM_H_
#define DACTYL_MODEL_TRANSFORM_H_

#include <cmath>

namespace dactyl {

struct Vec3 {
  float x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float Length(Vec3 a) { return std::sqrt(Dot(a, a)); }

// A rotation (its columns are the images of the unit axes) and a
// translation: p' = x * p.x + y * p.y + z * p.z + t.
struct Transform {
  Vec3 x{1, 0, 0};
  Vec3 y{0, 1, 0};
  Vec3 z{0, 0, 1};
  Vec3 t{0, 0, 0};

  // The transform applied to point p.
  Vec3 Apply(Vec3 p) const { return x * p.x + y * p.y + z * p.z + t; }
  // The rotation applied to direction d.
  Vec3 Rotate(Vec3 d) const { return x * d.x + y * d.y + z * d.z; }
};

// a * b: first b, then a.
inline Transform operator*(const Transform& a, const Transform& b) {
  return {a.Rotate(b.x), a.Rotate(b.y), a.Rotate(b.z), a.Apply(b.t)};
}

// The placement seen in the mirror x -> -x: S t S with S = diag(-1, 1, 1),
// still a rotation (no negative scale). How a left hand is made from the
// right one.
inline Transform MirroredX(const Transform& t) {
  return {{t.x.x, -t.x.y, -t.x.z},
          {-t.y.x, t.y.y, t.y.z},
          {-t.z.x, t.z.y, t.z.z},
          {-t.t.x, t.t.y, t.t.z}};
}

}  // namespace dactyl

#endif  // DACTYL_MODEL_TRANSFORM_H_
