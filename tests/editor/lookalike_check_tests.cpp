// SPDX-License-Identifier: MIT
// The Look-alikes tab's check apart from any window: on its own thread,
// with the silhouettes rendered in that thread's own GL context, it finds
// what `dactyl check --confusable` finds, by name, once.
#include "dactyl/editor/lookalike_check.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "test_util.h"

namespace dactyl::editor {
namespace {

TEST(LookalikeCheckTest, FindsTheFixturesPairByNameOnItsOwnThread) {
  const HandModel model = testing::LoadBundledHand();
  const std::optional<app::HandMeshes> meshes =
      app::LoadHandMeshesOrReport(model, testing::SourcePath(""), {});
  ASSERT_TRUE(meshes.has_value());
  const Alphabet alphabet = testing::LoadFixture();
  LookalikeCheck check(model, *meshes);
  ASSERT_TRUE(check.Start(alphabet));
  EXPECT_FALSE(check.Start(alphabet));  // One run at a time.
  for (int i = 0; i < 3000 && check.busy(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::optional<LookalikeResult> result = check.Poll();
  ASSERT_TRUE(result.has_value());
  EXPECT_FALSE(check.Poll().has_value());  // Delivered once.
  EXPECT_EQ(result->pairs.size(), 45u);    // Every pair of the 10 letters.
  EXPECT_EQ(result->flagged, 1);
  ASSERT_FALSE(result->pairs.empty());
  // Closest first; the flagged pair is E / O, its silhouettes measured.
  for (size_t i = 1; i < result->pairs.size(); ++i) {
    EXPECT_LE(result->pairs[i - 1].likeness.distance, result->pairs[i].likeness.distance);
  }
  for (const LookalikeResult::Pair& p : result->pairs) {
    if (!p.alike) continue;
    EXPECT_EQ(p.a + "/" + p.b, "E/O");
    EXPECT_GT(p.likeness.overlap, 0.8f) << result->problems.ToString();
  }
}

}  // namespace
}  // namespace dactyl::editor
