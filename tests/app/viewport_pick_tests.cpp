// SPDX-License-Identifier: MIT
// The pointer in the 3D view: the ray through a part's projection meets
// that part first, mirrored for a left hand too; beside the hand it meets
// nothing; a dragged point stays on the plane facing the camera.
#include "dactyl/app/viewport_pick.h"

#include <gtest/gtest.h>

#include <glm/mat4x4.hpp>

#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/phase.h"
#include "test_util.h"

namespace dactyl::app {
namespace {

// Where model-space point p shows in a w x h view (top-left origin).
std::pair<float, float> Project(const gl::Camera& camera, Vec3 p, float w, float h) {
  const glm::vec4 c =
      camera.ProjectionMatrix(w / h) * camera.ViewMatrix() * glm::vec4(p.x, p.y, p.z, 1);
  return {(c.x / c.w + 1) / 2 * w, (1 - c.y / c.w) / 2 * h};
}

TEST(ViewportPickTest, TheRayThroughAPartMeetsItFirst) {
  const HandModel model = testing::LoadBundledHand();
  const CollisionModel collisions(model);
  Phase pose;
  pose[Dof::kIndex1x] = 30;
  std::vector<Transform> nodes(model.node_count());
  ComputeForwardKinematics(model, pose, nodes.data(), model.node_count());
  const gl::Camera camera;
  for (const char* name : {"index_3", "pinky_2", "thumb_3", "palm"}) {
    const int node = model.FindNode(name);
    const Vec3 point = nodes[node].Apply({0, model.nodes()[node].length * 0.5f, 0});
    const auto [x, y] = Project(camera, point, 640, 480);
    for (const bool mirror : {false, true}) {
      // A left hand is drawn mirrored: the point shows at -x.
      const auto [mx, my] =
          mirror ? Project(camera, {-point.x, point.y, point.z}, 640, 480) : std::pair{x, y};
      const Ray ray = RayThrough(camera, mx, my, 640, 480, mirror);
      float distance = 0;
      const int hit = PickCapsule(collisions, nodes.data(), ray, &distance);
      ASSERT_GE(hit, 0) << name;
      EXPECT_EQ(model.nodes()[collisions.capsules()[hit].node].name, name) << mirror;
      EXPECT_GT(distance, 0.3f);  // The camera stands well back.
    }
  }
  EXPECT_EQ(PickCapsule(collisions, nodes.data(), RayThrough(camera, 5, 5, 640, 480, false)), -1);
}

TEST(ViewportPickTest, ADraggedPointStaysOnThePlaneFacingTheCamera) {
  const gl::Camera camera;
  const Vec3 anchor{0.01f, 0.4f, 0.02f};
  const glm::vec3 f = camera.target() - camera.Eye();
  const Vec3 facing{f.x, f.y, f.z};
  Vec3 out;
  ASSERT_TRUE(OnFacingPlane(RayThrough(camera, 100, 300, 640, 480, false), anchor, facing, &out));
  EXPECT_NEAR(Dot(out - anchor, facing), 0, 1e-5);
  EXPECT_FALSE(OnFacingPlane({{0, 0, 0}, {1, 0, 0}}, anchor, {0, 0, 1}, &out));  // Along it.
}

}  // namespace
}  // namespace dactyl::app
