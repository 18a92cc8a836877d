// SPDX-License-Identifier: MIT
#include "dactyl/app/viewport_pick.h"

#include <cmath>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace dactyl::app {

Ray RayThrough(const gl::Camera& camera, float x, float y, float width, float height, bool mirror) {
  const glm::mat4 inverse =
      glm::inverse(camera.ProjectionMatrix(width / std::fmax(height, 1.f)) * camera.ViewMatrix());
  const float nx = 2 * x / std::fmax(width, 1.f) - 1;
  const float ny = 1 - 2 * y / std::fmax(height, 1.f);
  glm::vec4 near = inverse * glm::vec4(nx, ny, -1, 1);
  glm::vec4 far = inverse * glm::vec4(nx, ny, 1, 1);
  near /= near.w;
  far /= far.w;
  Vec3 origin{near.x, near.y, near.z};
  Vec3 direction{far.x - near.x, far.y - near.y, far.z - near.z};
  if (mirror) {
    origin.x = -origin.x;
    direction.x = -direction.x;
  }
  direction = direction * (1 / std::sqrt(Dot(direction, direction)));
  return {origin, direction};
}

int PickCapsule(const CollisionModel& collisions, const Transform* nodes, const Ray& ray,
                float* hit_distance, Vec3* axis_point) {
  constexpr float kReach = 10;  // Metres: the ray as a long segment.
  const Vec3 end = ray.origin + ray.direction * kReach;
  int best = -1;
  float best_t = INFINITY;
  Vec3 best_point{};
  for (size_t i = 0; i < collisions.capsules().size(); ++i) {
    const CollisionCapsule& c = collisions.capsules()[i];
    const Vec3 a = nodes[c.node].Apply(c.a), b = nodes[c.node].Apply(c.b);
    if (SegmentDistanceSquared(ray.origin, end, a, b) > c.radius * c.radius) continue;
    // How far along the ray: the capsule's axis point nearest the ray,
    // projected on it, less the radius.
    const Vec3 ab = b - a;
    float s = 0.5f;
    const float len2 = Dot(ab, ab);
    if (len2 > 0) {
      // Closest points of two lines, clamped to the capsule's axis.
      const Vec3 w = a - ray.origin;
      const float bb = Dot(ab, ray.direction), d = Dot(ray.direction, w), e = Dot(ab, w);
      const float denom = len2 - bb * bb;
      s = denom > 1e-12f ? (bb * d - e) / denom : 0.f;
      s = std::fmin(std::fmax(s, 0.f), 1.f);
    }
    const Vec3 p = a + ab * s;
    const float t = Dot(p - ray.origin, ray.direction) - c.radius;
    if (t < best_t) {
      best_t = t;
      best = static_cast<int>(i);
      best_point = p;
    }
  }
  if (hit_distance != nullptr) *hit_distance = best_t;
  if (axis_point != nullptr) *axis_point = best_point;
  return best;
}

bool OnFacingPlane(const Ray& ray, Vec3 point, Vec3 facing, Vec3* out) {
  const float denom = Dot(ray.direction, facing);
  if (std::fabs(denom) < 1e-6f) return false;
  const float t = Dot(point - ray.origin, facing) / denom;
  *out = ray.origin + ray.direction * t;
  return true;
}

}  // namespace dactyl::app
