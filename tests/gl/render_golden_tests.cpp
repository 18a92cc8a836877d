// SPDX-License-Identifier: MIT
// Golden-image tests: headless renders (EGL, llvmpipe) of the rest pose and
// of fixture phases from two views, compared with the PNGs committed under
// tests/data/golden. Run with DACTYL_UPDATE_GOLDEN=1 to rewrite them (then
// look at every image before committing it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "gl_test_hand.h"
#include "test_util.h"

namespace dactyl::gl {
namespace {

constexpr int kSize = 200;
// A pixel may differ by this much in a channel (rasterizer rounding)...
constexpr int kChannelTolerance = 12;
// ...and this share of pixels may differ by more.
constexpr double kPixelTolerance = 0.005;

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new testing::GlTestHand;
    ASSERT_NO_FATAL_FAILURE(testing::SetUpGlTestHand(kSize, gl_));
    model_ = gl_->model.get();
    target_ = gl_->target.get();
    renderer_ = new HandRenderer;
    const Problems drawing = renderer_->Init(*model_, gl_->meshes);
    ASSERT_FALSE(drawing.HasErrors()) << drawing.ToString();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete gl_;
  }

  Image Render(const Phase& pose, View view, RenderOptions options = {}) {
    std::vector<Transform> nodes(model_->node_count());
    EXPECT_TRUE(
        ComputeForwardKinematics(*model_, pose, nodes.data(), static_cast<int>(nodes.size())));
    Camera camera;
    camera.SetView(view);
    target_->Bind();
    renderer_->Draw(nodes.data(), camera, kSize, kSize, options);
    Image image;
    target_->Read(&image);
    return image;
  }

  Phase Hold(const std::string& letter) {
    const Alphabet a = testing::LoadFixture();
    return a.letters[a.FindLetter(letter)].gesture.Hold();
  }

  // Compares with (or, when updating, writes) golden image `name`.
  void ExpectGolden(const Image& image, const std::string& name) {
    const std::string path = testing::TestData("golden/" + name + ".png");
    const char* update = std::getenv("DACTYL_UPDATE_GOLDEN");
    if (update != nullptr && std::string(update) == "1") {
      ASSERT_FALSE(WritePng(path, image).HasErrors());
      std::printf("wrote %s\n", path.c_str());
      return;
    }
    const Result<Image> golden = ReadPng(path);
    ASSERT_TRUE(golden.ok()) << golden.problems.ToString();
    const ImageDifference d = CompareImages(image, *golden.value, kChannelTolerance);
    EXPECT_TRUE(d.same_size);
    if (d.differing_fraction > kPixelTolerance) {
      WritePng(::testing::TempDir() + name + "_actual.png", image);
    }
    EXPECT_LE(d.differing_fraction, kPixelTolerance)
        << name << ": " << d.differing_pixels << " pixels differ (max " << d.max_channel_difference
        << "); actual image written to " << ::testing::TempDir() << name << "_actual.png";
  }

  static testing::GlTestHand* gl_;
  static HandModel* model_;
  static OffscreenTarget* target_;
  static HandRenderer* renderer_;
};

testing::GlTestHand* RenderTest::gl_ = nullptr;
HandModel* RenderTest::model_ = nullptr;
OffscreenTarget* RenderTest::target_ = nullptr;
HandRenderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, ContextIsCoreOpenGL) {
  EXPECT_NE(gl_->context->Version().find("Core"), std::string::npos) << gl_->context->Version();
  EXPECT_GT(renderer_->triangle_count(), 545);  // Smoother than the paper's.
}

TEST_F(RenderTest, RestPoseFromTheViewer) {
  ExpectGolden(Render({}, View::kViewer), "rest_viewer");
}
TEST_F(RenderTest, RestPoseFromTheSide) { ExpectGolden(Render({}, View::kSide), "rest_side"); }
TEST_F(RenderTest, LetterAFromTheViewer) {
  ExpectGolden(Render(Hold("A"), View::kViewer), "A_viewer");
}
TEST_F(RenderTest, LetterAFromTheSide) { ExpectGolden(Render(Hold("A"), View::kSide), "A_side"); }
TEST_F(RenderTest, LetterLFromTheViewer) {
  ExpectGolden(Render(Hold("L"), View::kViewer), "L_viewer");
}
TEST_F(RenderTest, LetterLFromTheSigner) {
  ExpectGolden(Render(Hold("L"), View::kSigner), "L_signer");
}

TEST_F(RenderTest, AWrongPoseFailsTheComparison) {
  // The A hold with the index straightened must not pass as A.
  Phase wrong = Hold("A");
  wrong[Dof::kIndex1x] = 0;
  wrong[Dof::kIndex2x] = 0;
  const Result<Image> golden = ReadPng(testing::TestData("golden/A_viewer.png"));
  ASSERT_TRUE(golden.ok());
  const ImageDifference d =
      CompareImages(Render(wrong, View::kViewer), *golden.value, kChannelTolerance);
  // Well past the tolerance (1.8 % of the pixels differ against 0.5 %).
  EXPECT_GT(d.differing_fraction, 2 * kPixelTolerance);
}

TEST_F(RenderTest, TheHandFillsAGoodPartOfTheFrame) {
  const Image image = Render({}, View::kViewer);
  const double covered = NonBackgroundFraction(image, 40);
  EXPECT_GT(covered, 0.10);
  EXPECT_LT(covered, 0.60);
}

TEST_F(RenderTest, SkeletonOverlayAndTintsChangeThePicture) {
  const Image plain = Render(Hold("L"), View::kViewer);
  RenderOptions skeleton;
  skeleton.skeleton = skeleton.joint_axes = true;
  EXPECT_GT(CompareImages(plain, Render(Hold("L"), View::kViewer, skeleton), 30).differing_pixels,
            200);
  renderer_->SetTint(model_->FindNode("index_3"), {1, 0, 0, 1});
  const Image tinted = Render(Hold("L"), View::kViewer);
  renderer_->ClearTints();
  const ImageDifference d = CompareImages(plain, tinted, 30);
  EXPECT_GT(d.differing_pixels, 50);
  EXPECT_LT(d.differing_fraction, 0.05);  // Only the fingertip.
  EXPECT_EQ(CompareImages(plain, Render(Hold("L"), View::kViewer), 0).differing_pixels, 0);
}

}  // namespace
}  // namespace dactyl::gl
