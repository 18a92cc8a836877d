// SPDX-License-Identifier: MIT
// What the skinned glTF export tests start from: the bundled hand, its
// segments joined into a skin (SkinFromSegments) and the international
// alphabet, and where our FK and PoseSkinJoints put the joints in a pose.
#ifndef DACTYL_TESTS_RUNTIME_EXPORT_SKINNED_EXPORT_FIXTURE_H_
#define DACTYL_TESTS_RUNTIME_EXPORT_SKINNED_EXPORT_FIXTURE_H_

#include <gtest/gtest.h>

#include <vector>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"
#include "test_util.h"

namespace dactyl::testing {

class SkinnedExportFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadBundledHand();
    const std::vector<Mesh> meshes =
        *LoadHandMeshes(model_, SourcePath("assets/hand/hand.json")).value;
    rest_.resize(model_.node_count());
    ComputeForwardKinematics(model_, Phase{}, rest_.data(), model_.node_count());
    skin_ = SkinFromSegments(model_, meshes, rest_.data());
    alphabet_ = *LoadAlphabet(SourcePath("alphabets/international")).value;
  }
  // The joints' model-space placements in `pose`: PoseSkinJoints' skinning
  // transforms times the bind placements.
  std::vector<Transform> PosedJoints(const Phase& pose) const {
    std::vector<Transform> now(model_.node_count()), transforms(skin_.joint_count());
    ComputeForwardKinematics(model_, pose, now.data(), model_.node_count());
    PoseSkinJoints(skin_, rest_.data(), now.data(), transforms.data());
    for (int j = 0; j < skin_.joint_count(); ++j) {
      transforms[j] = transforms[j] * skin_.joints[j].bind;
    }
    return transforms;
  }

  HandModel model_;
  std::vector<Transform> rest_;  // The model's FK in the rest pose.
  Skin skin_;
  Alphabet alphabet_;
};

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_RUNTIME_EXPORT_SKINNED_EXPORT_FIXTURE_H_
