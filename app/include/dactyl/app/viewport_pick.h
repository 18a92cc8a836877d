// SPDX-License-Identifier: MIT
// The mouse in the 3D view: the ray under the pointer, the hand's part it
// meets first (by the collision capsules, which follow the skin), and the
// point on the plane facing the camera where a dragged point goes. Pure
// math: no GL calls.
#ifndef DACTYL_APP_VIEWPORT_PICK_H_
#define DACTYL_APP_VIEWPORT_PICK_H_

#include "dactyl/collision/collision.h"
#include "dactyl/gl/camera.h"
#include "dactyl/model/transform.h"

namespace dactyl::app {

struct Ray {
  Vec3 origin;
  Vec3 direction;  // Unit length.
};

// The ray through the pointer at (x, y) pixels of a view `width` x
// `height` (top-left origin), in model space; `mirror`: the hand is drawn
// as a left one (mirrored across x = 0), so the ray is mirrored back.
Ray RayThrough(const gl::Camera& camera, float x, float y, float width, float height, bool mirror);

// The capsule the ray meets first (index into collisions.capsules()), or -1;
// *hit_distance: how far along the ray; *axis_point: the point of the
// capsule's axis nearest the ray (model space), what a drag takes hold of.
int PickCapsule(const CollisionModel& collisions, const Transform* nodes, const Ray& ray,
                float* hit_distance = nullptr, Vec3* axis_point = nullptr);

// Where the ray crosses the plane through `point` that faces the ray's
// direction `facing` (the camera's); false when it runs along the plane.
bool OnFacingPlane(const Ray& ray, Vec3 point, Vec3 facing, Vec3* out);

}  // namespace dactyl::app

#endif  // DACTYL_APP_VIEWPORT_PICK_H_
