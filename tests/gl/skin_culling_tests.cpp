// SPDX-License-Identifier: MIT
// The bundled skin drawn with its folding triangles double-sided and the
// rest culled (the default) against every triangle double-sided: the same
// picture in every hold of both bundled alphabets and at both limits of
// every rotational DOF, from the viewer's view and the side. The control,
// every back face culled, must show holes where the thumb crosses the palm.
// Also the rule itself (skin_folds.h) on small meshes. Renders that differ
// are written to /tmp/wt-render/ to be looked at.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>

#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/image.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin_folds.h"
#include "gl_test_hand.h"
#include "test_util.h"

namespace dactyl::gl {
namespace {

constexpr int kSize = 320;
// The split and the all double-sided drawing draw the same triangles but
// for back faces that no fold brings in front. They differ only where a
// back face ties in depth with a front face along a contour (a finger's
// edge over the palm, the silhouette) and 8x MSAA samples it: on llvmpipe
// 363 of 430 renders of the bundled skin (27,452 triangles) differ at all,
// by at most 11 pixels of 102,400 by more than 2/255, of which at most 3 by
// more than 24 (X's first phase from the side: scattered pixels along the
// fingers' contours; with the 38,228-triangle skin before it, 9), while
// the control's holes take 12 to 105 pixels off by more than 24. (A CPU
// rasterizer of the skinned mesh found no culled back face nearest to the
// eye but single contour triangles.) So: at most kNoisePixels pixels a
// render off by more than kChannelTolerance.
constexpr int kChannelTolerance = 2;
constexpr int kNoisePixels = 12;
// The control's holes: a pose "shows holes" when this many pixels differ
// by more than kHoleTolerance.
constexpr int kHoleTolerance = 24;
constexpr int kHolePixels = 20;

struct Pose {
  std::string name;  // "international D hold", "wrist_x 80", ...
  Phase phase;
  bool mirror = false;
  bool thumb_across = false;  // One of D, E, F, K, O, X, Z.
  bool all_views = false;     // Also from the signer's view and the top.
};

// Every phase but the release of every letter of the bundled alphabet in
// `dir`.
void AddAlphabet(const std::string& dir, std::vector<Pose>* poses) {
  const Result<Alphabet> alphabet = LoadAlphabet(testing::SourcePath(dir));
  ASSERT_TRUE(alphabet.ok()) << alphabet.problems.ToString();
  const std::set<std::string> across = {"D", "E", "F", "K", "O", "X", "Z"};
  for (const Letter& letter : alphabet.value->letters) {
    ASSERT_TRUE(letter.gesture.IsValid()) << dir << " " << letter.name;
    for (int p = 0; p < letter.gesture.ReleaseIndex(); ++p) {
      Pose pose;
      pose.name = dir + " " + letter.name + " phase " + std::to_string(p);
      pose.phase = letter.gesture.phases[p];
      pose.mirror = alphabet.value->handedness == Handedness::kLeft;
      pose.thumb_across = across.count(letter.name) > 0;
      poses->push_back(pose);
    }
  }
}

// Both limits of every rotational DOF, the others at rest (as
// docs/images/skin_limits.png shows them).
void AddDofLimits(std::vector<Pose>* poses) {
  for (int d = 0; d < kDofCount; ++d) {
    const DofInfo& info = GetDofInfo(d);
    if (info.unit != DofUnit::kDegrees) continue;
    for (float limit : {info.min, info.max}) {
      Pose pose;
      pose.name = std::string(info.name) + " " + std::to_string(static_cast<int>(limit));
      pose.phase[d] = limit;
      pose.all_views = true;
      poses->push_back(pose);
    }
  }
}

// `b` with the pixels where `a` differs by more than `tolerance` in red.
Image Marked(const Image& a, const Image& b, int tolerance) {
  Image marked = b;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        if (std::abs(a.Pixel(x, y)[c] - b.Pixel(x, y)[c]) <= tolerance) continue;
        uint8_t* p = marked.Pixel(x, y);
        p[0] = 255, p[1] = 0, p[2] = 0;
      }
    }
  }
  return marked;
}

class SkinCullingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new testing::GlTestHand;
    ASSERT_NO_FATAL_FAILURE(testing::SetUpGlTestHand(kSize, gl_));
    model_ = gl_->model.get();
    meshes_ = &gl_->meshes;
    target_ = gl_->target.get();
    Result<Skin> skin = LoadGltfSkin(testing::SourcePath("assets/hand/skin.glb"), *model_, nullptr);
    ASSERT_TRUE(skin.ok()) << skin.problems.ToString();
    skin_ = new Skin(std::move(*skin.value));
    renderer_ = new HandRenderer;
    const Problems problems = renderer_->Init(*model_, *meshes_, skin_);
    ASSERT_FALSE(problems.HasErrors()) << problems.ToString();
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete skin_;
    delete gl_;
  }

  // The pose drawn with `culling`, the camera close on the middle of the
  // palm (as in skinned_render_tests.cpp).
  static Image Render(const Pose& pose, View view, SkinCulling culling) {
    std::vector<Transform> nodes(model_->node_count());
    EXPECT_TRUE(ComputeForwardKinematics(*model_, pose.phase, nodes.data(), model_->node_count()));
    const Vec3 middle = nodes[model_->FindNode("palm")].Apply({0, 0.06f, 0});
    Camera camera;
    camera.SetView(view);
    camera.set_target({pose.mirror ? -middle.x : middle.x, middle.y, middle.z});
    camera.set_distance(0.45f);
    RenderOptions options;
    options.mirror = pose.mirror;
    options.skin_culling = culling;
    target_->Bind();
    renderer_->Draw(nodes.data(), camera, kSize, kSize, options);
    Image image;
    target_->Read(&image);
    return image;
  }

  static testing::GlTestHand* gl_;
  static HandModel* model_;
  static std::vector<Mesh>* meshes_;
  static Skin* skin_;
  static OffscreenTarget* target_;
  static HandRenderer* renderer_;
};

testing::GlTestHand* SkinCullingTest::gl_ = nullptr;
HandModel* SkinCullingTest::model_ = nullptr;
std::vector<Mesh>* SkinCullingTest::meshes_ = nullptr;
Skin* SkinCullingTest::skin_ = nullptr;
OffscreenTarget* SkinCullingTest::target_ = nullptr;
HandRenderer* SkinCullingTest::renderer_ = nullptr;

TEST_F(SkinCullingTest, OnlyTheHeelIsDoubleSided) {
  const int double_sided = renderer_->skin_double_sided_triangle_count();
  std::printf("%d of %d triangles double-sided\n", double_sided, renderer_->skin_triangle_count());
  EXPECT_EQ(renderer_->skin_triangle_count(), skin_->mesh.triangle_count());
  EXPECT_GT(double_sided, 0);
  EXPECT_LT(double_sided, renderer_->skin_triangle_count() / 5);
  // Drawn all culled or all double-sided, the same triangles.
  EXPECT_EQ(renderer_->triangle_count(), skin_->mesh.triangle_count());
}

TEST_F(SkinCullingTest, TheSplitDrawsAsAllDoubleSided) {
  std::vector<Pose> poses;
  AddAlphabet("alphabets/international", &poses);
  AddAlphabet("alphabets/german", &poses);
  AddDofLimits(&poses);
  // The left hand too, where the thumb crosses the palm.
  for (size_t i = 0, n = poses.size(); i < n; ++i) {
    if (!poses[i].thumb_across || poses[i].name.rfind("alphabets/international", 0) != 0) continue;
    Pose mirrored = poses[i];
    mirrored.name += " mirrored";
    mirrored.mirror = !mirrored.mirror;
    poses.push_back(mirrored);
  }
  int worst = 0, images = 0, with_any = 0, most = 0;
  for (const Pose& pose : poses) {
    for (View view : {View::kViewer, View::kSide, View::kSigner, View::kTop}) {
      if (!pose.all_views && (view == View::kSigner || view == View::kTop)) continue;
      const std::string name = pose.name + " " + std::string(ViewName(view));
      const Image split = Render(pose, view, SkinCulling::kWhereItCannotFold);
      const Image all = Render(pose, view, SkinCulling::kNone);
      const ImageDifference d = CompareImages(split, all, kChannelTolerance);
      const int over = static_cast<int>(d.differing_pixels);
      worst = std::max(worst, d.max_channel_difference);
      ++images;
      if (d.max_channel_difference > 0) ++with_any;
      most = std::max(most, over);
      EXPECT_LE(over, kNoisePixels)
          << name << ": " << over << " pixels differ by more than " << kChannelTolerance << " (max "
          << d.max_channel_difference << ")";
      if (over > kNoisePixels) {
        testing::SaveForLooking("cull " + name + " split", split);
        testing::SaveForLooking("cull " + name + " double_sided", all);
        testing::SaveForLooking("cull " + name + " marked", Marked(split, all, kChannelTolerance));
      }
    }
  }
  std::printf(
      "%d renders; %d differ at all; largest channel difference %d/255, at most %d pixels "
      "off by more than %d\n",
      images, with_any, worst, most, kChannelTolerance);
}

TEST_F(SkinCullingTest, CullingEveryBackFaceShowsHolesWhereTheThumbCrossesThePalm) {
  std::vector<Pose> poses;
  AddAlphabet("alphabets/international", &poses);
  AddAlphabet("alphabets/german", &poses);
  int with_holes = 0;
  for (const Pose& pose : poses) {
    if (!pose.thumb_across) continue;
    for (View view : {View::kViewer, View::kSide}) {
      const std::string name = pose.name + " " + std::string(ViewName(view));
      const Image culled = Render(pose, view, SkinCulling::kAll);
      const Image all = Render(pose, view, SkinCulling::kNone);
      const ImageDifference d = CompareImages(culled, all, kHoleTolerance);
      std::printf("%s, every back face culled: %d pixels off by more than %d (max %d)\n",
                  name.c_str(), static_cast<int>(d.differing_pixels), kHoleTolerance,
                  d.max_channel_difference);
      if (d.differing_pixels >= kHolePixels) {
        ++with_holes;
        testing::SaveForLooking("cull " + name + " all_culled", culled);
      }
    }
  }
  EXPECT_GE(with_holes, 1);
}

// A cube of 8 vertices and 12 triangles, wound counter-clockwise outside.
Mesh Cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
    m.normals.push_back(m.positions.back() - Vec3{0.5f, 0.5f, 0.5f});
  }
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return m;
}

TEST(SkinFoldsTest, ClosedOutwardMeshesAreToldApart) {
  const Mesh cube = Cube();
  EXPECT_TRUE(IsClosedAndOutward(cube));
  Mesh inward = cube;
  for (size_t t = 0; t < inward.indices.size(); t += 3) {
    std::swap(inward.indices[t + 1], inward.indices[t + 2]);
  }
  EXPECT_FALSE(IsClosedAndOutward(inward));
  Mesh open = cube;
  open.indices.resize(open.indices.size() - 3);
  EXPECT_FALSE(IsClosedAndOutward(open));
  // A vertex split along a seam (its copy at the same position) keeps it closed.
  Mesh seam = cube;
  seam.positions.push_back(seam.positions[7]);
  seam.normals.push_back(seam.normals[7]);
  std::replace(seam.indices.begin() + 30, seam.indices.end(), 7u, 8u);
  EXPECT_TRUE(IsClosedAndOutward(seam));
  EXPECT_FALSE(IsClosedAndOutward(Mesh{}));
}

TEST_F(SkinCullingTest, TheRuleFallsBackToDoubleSidedWhereItCannotTell) {
  const auto count = [](const std::vector<bool>& flags) {
    return static_cast<int>(std::count(flags.begin(), flags.end(), true));
  };
  const int triangles = skin_->mesh.triangle_count();
  const std::vector<bool> bundled = FoldingTriangles(*skin_, *model_);
  EXPECT_EQ(count(bundled), renderer_->skin_double_sided_triangle_count());
  // Every triangle with a vertex weighted to thumb_1 and to the palm or
  // the forearm (the thenar pad) is among them.
  const int forearm = model_->FindNode("forearm"), palm = model_->FindNode("palm"),
            thumb = model_->FindNode("thumb_1");
  int thenar = 0;
  for (int t = 0; t < triangles; ++t) {
    bool on_thumb_and_heel = false;
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = skin_->mesh.indices[3 * t + c];
      bool on_thumb = false, on_heel = false;
      for (int k = 0; k < kMaxSkinInfluences; ++k) {
        const int node = skin_->joints[skin_->joint_indices[v][k]].node;
        if (skin_->weights[v][k] <= 0) continue;
        on_thumb = on_thumb || node == thumb;
        on_heel = on_heel || node == palm || node == forearm;
      }
      on_thumb_and_heel = on_thumb_and_heel || (on_thumb && on_heel);
    }
    if (!on_thumb_and_heel) continue;
    ++thenar;
    EXPECT_TRUE(bundled[t]) << "triangle " << t;
  }
  EXPECT_GT(thenar, 1000);
  // An open skin: all.
  Skin open = *skin_;
  open.mesh.indices.resize(open.mesh.indices.size() - 3);
  EXPECT_EQ(count(FoldingTriangles(open, *model_)), triangles - 1);
  // A model without a thumb_1 (nothing to apply the rule by): all.
  std::vector<HandNode> nodes = model_->nodes();
  for (HandNode& node : nodes) {
    if (node.name == "thumb_1") node.name = "pollex_1";
  }
  HandModel renamed;
  ASSERT_TRUE(renamed.Set(nodes, model_->dip_factor()));
  EXPECT_EQ(count(FoldingTriangles(*skin_, renamed)), triangles);
  // The order: the folding triangles first, every triangle once.
  const SkinFaceOrder order = OrderSkinFaces(*skin_, *model_);
  EXPECT_EQ(order.double_sided_triangles, count(bundled));
  std::multiset<std::array<uint32_t, 3>> before, after;
  for (int t = 0; t < triangles; ++t) {
    before.insert({skin_->mesh.indices[3 * t], skin_->mesh.indices[3 * t + 1],
                   skin_->mesh.indices[3 * t + 2]});
    after.insert({order.indices[3 * t], order.indices[3 * t + 1], order.indices[3 * t + 2]});
  }
  EXPECT_EQ(before, after);
}

}  // namespace
}  // namespace dactyl::gl
