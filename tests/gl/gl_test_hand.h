// SPDX-License-Identifier: MIT
// What the GL tests draw with, set up once a test suite: the headless
// context, the bundled hand model and its segment meshes, and an 8x
// multisampled square target; and where their renders go to be looked at.
#ifndef DACTYL_TESTS_GL_GL_TEST_HAND_H_
#define DACTYL_TESTS_GL_GL_TEST_HAND_H_

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/image.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "test_util.h"

namespace dactyl::testing {

// Members are destroyed in reverse order: the target before the context
// it was made in.
struct GlTestHand {
  std::unique_ptr<gl::HeadlessContext> context;
  std::unique_ptr<HandModel> model;
  std::vector<Mesh> meshes;
  std::unique_ptr<gl::OffscreenTarget> target;
};

// Fills `hand`, its target `size` pixels square. Its failures are fatal
// to the caller: call it through ASSERT_NO_FATAL_FAILURE.
inline void SetUpGlTestHand(int size, GlTestHand* hand) {
  Result<std::unique_ptr<gl::HeadlessContext>> context = gl::HeadlessContext::Create();
  ASSERT_TRUE(context.ok()) << "no headless OpenGL: " << context.problems.ToString();
  hand->context = std::move(*context.value);
  hand->model = std::make_unique<HandModel>(LoadBundledHand());
  Result<std::vector<Mesh>> meshes =
      LoadHandMeshes(*hand->model, SourcePath("assets/hand/hand.json"));
  ASSERT_TRUE(meshes.ok()) << meshes.problems.ToString();
  hand->meshes = std::move(*meshes.value);
  hand->target = std::make_unique<gl::OffscreenTarget>();
  const Problems target = hand->target->Create(size, size, 8);
  ASSERT_FALSE(target.HasErrors()) << target.ToString();
}

// Writes `image` to /tmp/wt-render/NAME.png to be looked at, the spaces
// and slashes of NAME made underscores.
inline void SaveForLooking(std::string name, const gl::Image& image) {
  mkdir("/tmp/wt-render", 0755);
  std::replace(name.begin(), name.end(), ' ', '_');
  std::replace(name.begin(), name.end(), '/', '_');
  gl::WritePng("/tmp/wt-render/" + name + ".png", image);
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_GL_GL_TEST_HAND_H_
