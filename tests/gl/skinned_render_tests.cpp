// SPDX-License-Identifier: MIT
// The skin drawn on the GPU (headless, EGL on llvmpipe) against references
// whose maths is on the CPU: the rigid skin of the segments must draw as the
// segments do, and a skin with blended joints as its vertices skinned by
// SkinVertices and drawn as one rigid mesh. The renders are written to
// /tmp/wt-render/ to be looked at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <random>
#include <tuple>

#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/headless_context.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"
#include "gl_test_hand.h"
#include "test_util.h"

namespace dactyl::gl {
namespace {

constexpr int kSize = 256;
// Two renders "match" when the mean difference over all RGB channels is
// below 0.25/255 and at most 0.1 % of the pixels differ by more than 8/255
// in some channel (rounding on silhouette pixels). On llvmpipe the matches
// measure 0.000/255 and at most 0.003 %; the wrong blends the tests
// tell apart 0.3 to 1/255 and 1 to 3 %.
constexpr double kMeanTolerance = 0.25;
constexpr int kChannelTolerance = 8;
constexpr double kPixelTolerance = 0.001;

struct Match {
  double mean = 0;       // Mean absolute channel difference (0..255, RGB).
  double differing = 0;  // Share of pixels with a channel off by more than kChannelTolerance.
  bool ok() const { return mean < kMeanTolerance && differing <= kPixelTolerance; }
};

Match Measure(const Image& a, const Image& b) {
  Match m;
  if (a.width != b.width || a.height != b.height) return {255, 1};
  int64_t sum = 0, differing = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(a.Pixel(x, y)[c] - b.Pixel(x, y)[c]);
        sum += d;
        worst = std::max(worst, d);
      }
      if (worst > kChannelTolerance) ++differing;
    }
  }
  const double pixels = double(a.width) * a.height;
  m.mean = double(sum) / (3 * pixels);
  m.differing = double(differing) / pixels;
  return m;
}

std::string Describe(const Match& m) {
  char text[120];
  std::snprintf(text, sizeof(text),
                "mean difference %.3f/255, %.3f %% of pixels off by more than %d/255", m.mean,
                100 * m.differing, kChannelTolerance);
  return text;
}

std::ostream& operator<<(std::ostream& out, const Match& m) { return out << Describe(m); }

// Fingers bent, the thumb across, the wrist flexed and turned, the forearm
// rotated: no segment at its rest placement.
Phase BentPose() {
  Phase p;
  p[Dof::kHandY] = 35;
  p[Dof::kWristZ] = -15;
  p[Dof::kWristX] = 30;
  p[Dof::kThumb1x] = 30;
  p[Dof::kThumb2x] = 40;
  p[Dof::kIndex1x] = 60;
  p[Dof::kIndex2x] = 70;
  p[Dof::kMiddle1x] = 85;
  p[Dof::kMiddle2x] = 95;
  p[Dof::kRing1x] = 30;
  p[Dof::kRing2x] = 20;
  p[Dof::kPinky1z] = -20;
  p[Dof::kPinky1x] = 10;
  return p;
}

// Random poses within the limits, the hand kept in the frame (no translation).
std::vector<Phase> RandomPoses(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Phase> poses(count);
  for (Phase& p : poses) {
    for (int d = 2; d < kDofCount; ++d) {
      const DofInfo& info = GetDofInfo(d);
      p[d] = std::uniform_real_distribution<float>(info.min, info.max)(rng);
    }
  }
  return poses;
}

// A rectangle of the image (pixels, y down).
struct Box {
  float left = kSize, right = 0, top = kSize, bottom = 0;
  // Within, or within a pixel of it.
  bool Holds(int x, int y) const {
    return x >= left - 1 && x <= right + 1 && y >= top - 1 && y <= bottom + 1;
  }
};

// The image rectangle that `mesh` placed by `node` projects into.
Box ProjectedBox(const Mesh& mesh, const Transform& node, const Camera& camera) {
  const glm::mat4 view_projection = camera.ProjectionMatrix(1) * camera.ViewMatrix();
  Box box;
  for (const Vec3& p : mesh.positions) {
    const Vec3 q = node.Apply(p);
    const glm::vec4 clip = view_projection * glm::vec4(q.x, q.y, q.z, 1);
    const float x = (clip.x / clip.w * 0.5f + 0.5f) * kSize;
    const float y = (0.5f - clip.y / clip.w * 0.5f) * kSize;
    box.left = std::min(box.left, x), box.right = std::max(box.right, x);
    box.top = std::min(box.top, y), box.bottom = std::max(box.bottom, y);
  }
  return box;
}

struct Changes {
  int changed = 0;     // Pixels off by more than 30/255 in some channel.
  int outside = 0;     // Of those, outside the box.
  int off_colour = 0;  // Of those, not of the colour looked for.
};

template <typename IsColour>
Changes CountChanges(const Image& before, const Image& after, const Box& box, IsColour is_colour) {
  Changes changes;
  for (int y = 0; y < before.height; ++y) {
    for (int x = 0; x < before.width; ++x) {
      const uint8_t* a = before.Pixel(x, y);
      const uint8_t* b = after.Pixel(x, y);
      if (std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])}) <= 30) {
        continue;
      }
      ++changes.changed;
      if (!box.Holds(x, y)) ++changes.outside;
      if (!is_colour(b)) ++changes.off_colour;
    }
  }
  return changes;
}

class SkinnedRenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new testing::GlTestHand;
    ASSERT_NO_FATAL_FAILURE(testing::SetUpGlTestHand(kSize, gl_));
    model_ = gl_->model.get();
    meshes_ = &gl_->meshes;
    target_ = gl_->target.get();
    rest_ = new std::vector<Transform>(model_->node_count());
    ASSERT_TRUE(ComputeForwardKinematics(*model_, Phase{}, rest_->data(), model_->node_count()));
    rigid_skin_ = new Skin(SkinFromSegments(*model_, *meshes_, rest_->data()));
    segments_ = new HandRenderer;
    const Problems plain = segments_->Init(*model_, *meshes_);
    ASSERT_FALSE(plain.HasErrors()) << plain.ToString();
    skinned_ = new HandRenderer;
    const Problems skinned = skinned_->Init(*model_, *meshes_, rigid_skin_);
    ASSERT_FALSE(skinned.HasErrors()) << skinned.ToString();
  }
  static void TearDownTestSuite() {
    delete skinned_;
    delete segments_;
    delete rigid_skin_;
    delete rest_;
    delete gl_;
  }

  static std::vector<Transform> Pose(const Phase& phase) {
    std::vector<Transform> nodes(model_->node_count());
    EXPECT_TRUE(ComputeForwardKinematics(*model_, phase, nodes.data(), model_->node_count()));
    return nodes;
  }

  // A camera closer than the default, aimed at the middle of the posed
  // palm (of the left hand when mirrored).
  static Camera Framing(const std::vector<Transform>& nodes, View view, bool mirror) {
    const Transform& palm = nodes[model_->FindNode("palm")];
    const Vec3 middle = palm.Apply({0, 0.06f, 0});
    Camera camera;
    camera.SetView(view);
    camera.set_target({mirror ? -middle.x : middle.x, middle.y, middle.z});
    camera.set_distance(0.45f);
    return camera;
  }

  static Image Render(HandRenderer* renderer, const std::vector<Transform>& nodes,
                      RenderOptions options = {}, View view = View::kViewer) {
    return Render(renderer, nodes, options, Framing(nodes, view, options.mirror));
  }
  static Image Render(HandRenderer* renderer, const std::vector<Transform>& nodes,
                      const RenderOptions& options, const Camera& camera) {
    target_->Bind();
    renderer->Draw(nodes.data(), camera, kSize, kSize, options);
    Image image;
    target_->Read(&image);
    return image;
  }

  // The pose drawn by the skinned renderer and by the segments.
  void ExpectSkinMatchesSegments(const Phase& phase, const std::string& name,
                                 RenderOptions options = {}, View view = View::kViewer) {
    const std::vector<Transform> nodes = Pose(phase);
    const Image skin = Render(skinned_, nodes, options, view);
    const Image segments = Render(segments_, nodes, options, view);
    testing::SaveForLooking(name + "_skin", skin);
    testing::SaveForLooking(name + "_segments", segments);
    const Match m = Measure(skin, segments);
    EXPECT_TRUE(m.ok()) << name << ": " << m;
    std::printf("%s: %s\n", name.c_str(), Describe(m).c_str());
    // Not two blank frames: the hand covers a good part of each.
    EXPECT_GT(NonBackgroundFraction(skin, 40), 0.05) << name;
  }

  static testing::GlTestHand* gl_;
  static HandModel* model_;
  static std::vector<Mesh>* meshes_;
  static std::vector<Transform>* rest_;
  static Skin* rigid_skin_;
  static OffscreenTarget* target_;
  static HandRenderer* segments_;
  static HandRenderer* skinned_;
};

testing::GlTestHand* SkinnedRenderTest::gl_ = nullptr;
HandModel* SkinnedRenderTest::model_ = nullptr;
std::vector<Mesh>* SkinnedRenderTest::meshes_ = nullptr;
std::vector<Transform>* SkinnedRenderTest::rest_ = nullptr;
Skin* SkinnedRenderTest::rigid_skin_ = nullptr;
OffscreenTarget* SkinnedRenderTest::target_ = nullptr;
HandRenderer* SkinnedRenderTest::segments_ = nullptr;
HandRenderer* SkinnedRenderTest::skinned_ = nullptr;

TEST_F(SkinnedRenderTest, TheSkinIsDrawnByDefaultAndTheSegmentsOnRequest) {
  EXPECT_FALSE(segments_->has_skin());
  EXPECT_TRUE(skinned_->has_skin());
  EXPECT_EQ(skinned_->triangle_count(), rigid_skin_->mesh.triangle_count());
  EXPECT_EQ(skinned_->skin_triangle_count(), rigid_skin_->mesh.triangle_count());
  EXPECT_EQ(skinned_->segment_triangle_count(), segments_->triangle_count());
  // The rigid skin holds the segments' triangles, no more.
  EXPECT_EQ(skinned_->triangle_count(), segments_->triangle_count());
  RenderOptions segments;
  segments.segments = true;
  const std::vector<Transform> nodes = Pose(BentPose());
  EXPECT_EQ(CompareImages(Render(skinned_, nodes, segments), Render(segments_, nodes), 0)
                .differing_pixels,
            0);
}

TEST_F(SkinnedRenderTest, TheRigidSkinDrawsAsTheSegments) {
  ExpectSkinMatchesSegments(BentPose(), "rigid_bent");
  ExpectSkinMatchesSegments(BentPose(), "rigid_bent_side", {}, View::kSide);
  ExpectSkinMatchesSegments(Phase{}, "rigid_rest");
}

TEST_F(SkinnedRenderTest, TheRigidSkinDrawsAsTheSegmentsMirrored) {
  RenderOptions mirror;
  mirror.mirror = true;
  ExpectSkinMatchesSegments(BentPose(), "rigid_bent_mirrored", mirror);
  ExpectSkinMatchesSegments(BentPose(), "rigid_bent_mirrored_signer", mirror, View::kSigner);
}

TEST_F(SkinnedRenderTest, TheRigidSkinDrawsAsTheSegmentsInRandomPoses) {
  const std::vector<Phase> poses = RandomPoses(8, 20261220);
  for (size_t i = 0; i < poses.size(); ++i) {
    RenderOptions options;
    options.mirror = i % 2 == 1;
    const View view = i % 4 < 2 ? View::kViewer : View::kSide;
    ExpectSkinMatchesSegments(poses[i], "rigid_random_" + std::to_string(i), options, view);
  }
}

TEST_F(SkinnedRenderTest, GhostsOverlaysAndKeptFramesAsForTheSegments) {
  // A solid hand, a ghost of another pose over it with the skeleton and
  // the axes, then a second hand into the right half without clearing the
  // background.
  const std::vector<Transform> solid = Pose(BentPose());
  const std::vector<Transform> ghost = Pose(RandomPoses(1, 7)[0]);
  Image frames[2];
  HandRenderer* renderers[2] = {skinned_, segments_};
  for (int r = 0; r < 2; ++r) {
    const Camera camera = Framing(solid, View::kViewer, false);
    target_->Bind();
    renderers[r]->Draw(solid.data(), camera, kSize, kSize, {});
    RenderOptions see_through;
    see_through.opacity = 0.4f;
    see_through.skeleton = see_through.joint_axes = true;
    renderers[r]->Draw(ghost.data(), camera, kSize, kSize, see_through);
    RenderOptions kept;
    kept.background = false;
    kept.mirror = true;
    renderers[r]->DrawInto(ghost.data(), camera, kSize / 2, 0, kSize / 2, kSize, kept);
    target_->Read(&frames[r]);
  }
  testing::SaveForLooking("ghost_overlay_skin", frames[0]);
  testing::SaveForLooking("ghost_overlay_segments", frames[1]);
  const Match m = Measure(frames[0], frames[1]);
  EXPECT_TRUE(m.ok()) << m;
  std::printf("ghost, overlay, kept frame: %s\n", Describe(m).c_str());
}

TEST_F(SkinnedRenderTest, TintsColourTheSkinAsTheSegments) {
  const int tip = model_->FindNode("index_3");
  ASSERT_GE(tip, 0);
  const std::vector<Transform> nodes = Pose(Phase{});
  const Image plain = Render(skinned_, nodes);
  skinned_->SetTint(tip, {1, 0, 0, 1});
  segments_->SetTint(tip, {1, 0, 0, 1});
  const Image tinted = Render(skinned_, nodes);
  const Image tinted_segments = Render(segments_, nodes);
  skinned_->ClearTints();
  segments_->ClearTints();
  testing::SaveForLooking("tint_index_3_skin", tinted);
  testing::SaveForLooking("tint_index_3_segments", tinted_segments);
  const Match m = Measure(tinted, tinted_segments);
  EXPECT_TRUE(m.ok()) << m;
  std::printf("tinted: %s\n", Describe(m).c_str());

  // The changed pixels lie within the fingertip's projection, and they
  // are red.
  const Box box = ProjectedBox((*meshes_)[tip], nodes[tip], Framing(nodes, View::kViewer, false));
  const Changes changes = CountChanges(
      plain, tinted, box, [](const uint8_t* c) { return c[0] > 2 * c[1] && c[0] > 2 * c[2]; });
  EXPECT_GT(changes.changed, 40);
  EXPECT_EQ(changes.outside, 0) << "fingertip at x " << box.left << ".." << box.right << ", y "
                                << box.top << ".." << box.bottom;
  EXPECT_LE(changes.off_colour, changes.changed / 10);
  EXPECT_EQ(CompareImages(plain, Render(skinned_, nodes), 0).differing_pixels, 0);
}

TEST_F(SkinnedRenderTest, PerVertexColoursAreTheAlbedo) {
  // Every vertex of the skin tone draws as no colours at all; a blue
  // fingertip, blue there only.
  Skin toned = *rigid_skin_;
  toned.colors.assign(toned.vertex_count(), Vec3{0.80f, 0.52f, 0.38f});
  Skin blue_tip = toned;
  const int tip = model_->FindNode("index_3");
  for (int v = 0; v < blue_tip.vertex_count(); ++v) {
    if (blue_tip.joint_indices[v][0] == tip) blue_tip.colors[v] = {0.15f, 0.25f, 0.9f};
  }
  HandRenderer toned_renderer, blue_renderer;
  ASSERT_FALSE(toned_renderer.Init(*model_, *meshes_, &toned).HasErrors());
  ASSERT_FALSE(blue_renderer.Init(*model_, *meshes_, &blue_tip).HasErrors());
  const std::vector<Transform> nodes = Pose(Phase{});
  const Image plain = Render(skinned_, nodes);
  EXPECT_EQ(CompareImages(plain, Render(&toned_renderer, nodes), 1).differing_pixels, 0);
  const Image blue = Render(&blue_renderer, nodes);
  testing::SaveForLooking("colours_blue_tip", blue);
  const Box box = ProjectedBox((*meshes_)[tip], nodes[tip], Framing(nodes, View::kViewer, false));
  const Changes changes =
      CountChanges(plain, blue, box, [](const uint8_t* c) { return c[2] > c[0] + 40; });
  EXPECT_GT(changes.changed, 40);
  EXPECT_EQ(changes.outside, 0);
  EXPECT_LE(changes.off_colour, changes.changed / 10);
}

TEST_F(SkinnedRenderTest, AFoldedTriangleIsShadedAsTheSkinAroundIt) {
  // A fold turns a triangle's back to the eye while its vertices' normals
  // still face it: every triangle of `folded` is wound the other way (so
  // it is not closed and outward, and all drawn double-sided), and it must
  // draw as the skin, not darkened by a normal turned away from the eye.
  // Seen from inside (normals turned inward too), a back face turns its
  // normal toward the eye: the same picture again.
  Skin folded = *rigid_skin_;
  for (size_t t = 0; t + 2 < folded.mesh.indices.size(); t += 3) {
    std::swap(folded.mesh.indices[t + 1], folded.mesh.indices[t + 2]);
  }
  Skin inside = folded;
  for (Vec3& n : inside.mesh.normals) n = n * -1.0f;
  HandRenderer folded_renderer, inside_renderer;
  ASSERT_FALSE(folded_renderer.Init(*model_, *meshes_, &folded).HasErrors());
  ASSERT_FALSE(inside_renderer.Init(*model_, *meshes_, &inside).HasErrors());
  const std::vector<Transform> nodes = Pose(BentPose());
  for (const bool mirror : {false, true}) {
    RenderOptions options;
    options.mirror = mirror;
    const Image plain = Render(skinned_, nodes, options);
    const std::string side = mirror ? "_left" : "";
    for (HandRenderer* renderer : {&folded_renderer, &inside_renderer}) {
      const Image image = Render(renderer, nodes, options);
      testing::SaveForLooking((renderer == &folded_renderer ? "folded" : "inside") + side, image);
      // Only the contours differ, where the near and the far side of a
      // segment tie in depth under MSAA; a fold darkened differs all over.
      const int64_t off = CompareImages(plain, image, 24).differing_pixels;
      std::printf("%s%s: %lld pixels off by more than 24/255, of %.0f the hand covers\n",
                  renderer == &folded_renderer ? "folded" : "inside", side.c_str(),
                  static_cast<long long>(off), NonBackgroundFraction(plain, 40) * kSize * kSize);
      EXPECT_LE(off, kSize * kSize / 400);
    }
  }
}

TEST_F(SkinnedRenderTest, ASkinThatDoesNotValidateIsRefused) {
  Skin bad_index = *rigid_skin_;
  bad_index.joint_indices[10][0] = static_cast<uint8_t>(bad_index.joint_count());
  Skin short_weights = *rigid_skin_;
  short_weights.weights.pop_back();
  Skin no_joints = *rigid_skin_;
  no_joints.joints.clear();
  Skin bad_triangle = *rigid_skin_;
  bad_triangle.mesh.indices[4] = static_cast<uint32_t>(bad_triangle.vertex_count());
  for (const Skin* skin : {&bad_index, &short_weights, &no_joints, &bad_triangle}) {
    std::string why;
    EXPECT_FALSE(ValidateSkin(*skin, *model_, &why));
    HandRenderer renderer;
    const Problems problems = renderer.Init(*model_, *meshes_, skin);
    EXPECT_TRUE(problems.HasErrors());
    EXPECT_NE(problems.ToString().find(why), std::string::npos) << problems.ToString();
    EXPECT_FALSE(renderer.has_skin());
  }
}

// SkinFromSegments with its joints blended: each finger segment's vertices
// within `band` of its joint (its node's origin) lean on the parent joint,
// up to half at the joint and a little on the grandparent past it; the
// order of the slots varies so that the first influence is either.
Skin BlendedSkin(const Skin& rigid, float band) {
  Skin skin = rigid;
  for (int v = 0; v < skin.vertex_count(); ++v) {
    const uint8_t j = skin.joint_indices[v][0];
    const int parent = skin.joints[j].parent;
    if (parent < 1) continue;  // The forearm and the palm stay rigid.
    const Vec3 local = Inverse(skin.joints[j].bind).Apply(skin.mesh.positions[v]);
    const float lean = 0.5f * (1 - std::clamp(local.y / band, 0.f, 1.f));
    if (lean <= 0) continue;
    const int grandparent = skin.joints[parent].parent;
    if (local.y < 0 && grandparent >= 1) {
      skin.joint_indices[v] = {j, uint8_t(parent), uint8_t(grandparent), 0};
      skin.weights[v] = {0.45f, 0.45f, 0.1f, 0};
    } else if (v % 2 == 0) {
      skin.joint_indices[v] = {j, uint8_t(parent), 0, 0};
      skin.weights[v] = {1 - lean, lean, 0, 0};
    } else {
      skin.joint_indices[v] = {0, uint8_t(parent), 0, j};
      skin.weights[v] = {0, lean, 0, 1 - lean};
    }
  }
  return skin;
}

// Other blends than SkinVertices', for the comparison to tell apart.
enum class Blend { kSkinVertices, kLinear, kDualQuaternionsUnflipped };

Mesh CpuSkinned(const Skin& skin, const std::vector<Transform>& joints, Blend blend) {
  Mesh mesh;
  mesh.indices = skin.mesh.indices;
  if (blend == Blend::kSkinVertices) {
    SkinVertices(skin, joints.data(), nullptr, &mesh.positions, &mesh.normals);
    return mesh;
  }
  for (int v = 0; v < skin.vertex_count(); ++v) {
    const Vec3 p = skin.mesh.positions[v], n = skin.mesh.normals[v];
    Vec3 position, normal;
    if (blend == Blend::kLinear) {
      for (int k = 0; k < kMaxSkinInfluences; ++k) {
        const float w = skin.weights[v][k];
        const Transform& t = joints[skin.joint_indices[v][k]];
        position = position + t.Apply(p) * w;
        normal = normal + t.Rotate(n) * w;
      }
      normal = normal * (1 / std::sqrt(Dot(normal, normal)));
    } else {
      // Summed as they come, never flipped, then normalised.
      float real[4] = {0, 0, 0, 0}, dual[4] = {0, 0, 0, 0};
      for (int k = 0; k < kMaxSkinInfluences; ++k) {
        const DualQuaternion dq = ToDualQuaternion(joints[skin.joint_indices[v][k]]);
        for (int c = 0; c < 4; ++c) {
          real[c] += skin.weights[v][k] * dq.real[c];
          dual[c] += skin.weights[v][k] * dq.dual[c];
        }
      }
      const float len =
          std::sqrt(real[0] * real[0] + real[1] * real[1] + real[2] * real[2] + real[3] * real[3]);
      for (int c = 0; c < 4; ++c) {
        real[c] /= len;
        dual[c] /= len;
      }
      const float w = real[0], dw = dual[0];
      const glm::vec3 u(real[1], real[2], real[3]), d(dual[1], dual[2], dual[3]);
      const glm::vec3 t = 2.f * (w * d - dw * u + glm::cross(u, d));
      const auto rotate = [&](Vec3 a) {
        const glm::vec3 x(a.x, a.y, a.z);
        const glm::vec3 c = 2.f * glm::cross(u, x);
        const glm::vec3 r = x + c * w + glm::cross(u, c);
        return Vec3{r.x, r.y, r.z};
      };
      position = rotate(p) + Vec3{t.x, t.y, t.z};
      normal = rotate(n);
    }
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
  }
  return mesh;
}

// How many vertices blend joints whose rotations lie in opposite
// hemispheres (as ToDualQuaternion gives them) at these joint transforms.
int AntipodalVertices(const Skin& skin, const std::vector<Transform>& joints) {
  int count = 0;
  for (int v = 0; v < skin.vertex_count(); ++v) {
    const float* first = nullptr;
    DualQuaternion dq0;
    for (int k = 0; k < kMaxSkinInfluences; ++k) {
      if (skin.weights[v][k] <= 0) continue;
      const DualQuaternion dq = ToDualQuaternion(joints[skin.joint_indices[v][k]]);
      if (first == nullptr) {
        dq0 = dq;
        first = dq0.real;
        continue;
      }
      const float dot = dq.real[0] * first[0] + dq.real[1] * first[1] + dq.real[2] * first[2] +
                        dq.real[3] * first[3];
      if (dot < 0) {
        ++count;
        break;
      }
    }
  }
  return count;
}

class BlendedSkinTest : public SkinnedRenderTest {
 protected:
  // The blended skin drawn by the GPU, and its vertices skinned on the CPU
  // by `blend` drawn as one rigid mesh in model space.
  void RenderBoth(const Phase& phase, Blend blend, RenderOptions options, Image* gpu, Image* cpu,
                  View view = View::kViewer, float band = kBand) {
    const Skin skin = BlendedSkin(*rigid_skin_, band);
    const std::vector<Transform> nodes = Pose(phase);
    HandRenderer skinned;
    ASSERT_FALSE(skinned.Init(*model_, *meshes_, &skin).HasErrors());
    const Camera camera = Framing(nodes, view, options.mirror);
    *gpu = Render(&skinned, nodes, options, camera);
    std::vector<Transform> joints(skin.joint_count());
    PoseSkinJoints(skin, rest_->data(), nodes.data(), joints.data());
    std::vector<Mesh> one_mesh(model_->node_count());
    one_mesh[0] = CpuSkinned(skin, joints, blend);
    HandRenderer rigid;
    ASSERT_FALSE(rigid.Init(*model_, one_mesh).HasErrors());
    *cpu = Render(&rigid, std::vector<Transform>(model_->node_count()), options, camera);
  }

  static constexpr float kBand = 0.012f;      // m
  static constexpr float kWideBand = 0.045f;  // m: whole phalanges blended
};

TEST_F(BlendedSkinTest, TheShaderBlendsAsSkinVertices) {
  for (bool mirrored : {false, true}) {
    const std::string name = mirrored ? "blended_bent_mirrored" : "blended_bent";
    RenderOptions options;
    options.mirror = mirrored;
    Image gpu, cpu;
    RenderBoth(BentPose(), Blend::kSkinVertices, options, &gpu, &cpu);
    testing::SaveForLooking(name + "_gpu", gpu);
    testing::SaveForLooking(name + "_cpu", cpu);
    const Match m = Measure(gpu, cpu);
    EXPECT_TRUE(m.ok()) << name << ": " << m;
    std::printf("%s: %s\n", name.c_str(), Describe(m).c_str());
    // The blend shows: the rigid skin draws the pose otherwise.
    const Match rigid = Measure(gpu, Render(skinned_, Pose(BentPose()), options));
    EXPECT_FALSE(rigid.ok()) << name << " against the rigid skin: " << rigid;
    std::printf("%s against the rigid skin: %s\n", name.c_str(), Describe(rigid).c_str());
  }
  const std::vector<Phase> poses = RandomPoses(4, 99);
  for (size_t i = 0; i < poses.size(); ++i) {
    Image gpu, cpu;
    RenderBoth(poses[i], Blend::kSkinVertices, {}, &gpu, &cpu);
    testing::SaveForLooking("blended_random_" + std::to_string(i) + "_gpu", gpu);
    const Match m = Measure(gpu, cpu);
    EXPECT_TRUE(m.ok()) << "random pose " << i << ": " << m;
    std::printf("blended random pose %zu: %s\n", i, Describe(m).c_str());
  }
}

// The blended skin with two corrective shapes driven by the wrist's
// flexion and the index's MCP flexion: the palm's skin near the wrist
// swells 6 mm along its normals as the wrist flexes to 80 degrees, the
// index's proximal phalanx 4 mm as it flexes to 90.
Skin CorrectedSkin(const Skin& blended, const HandModel& model) {
  Skin skin = blended;
  const int palm = model.FindNode("palm"), index = model.FindNode("index_1");
  const float kPi = 3.14159265f;
  for (const auto& [node, to, swell] :
       {std::tuple{palm, 80.f, 0.006f}, std::tuple{index, 90.f, 0.004f}}) {
    SkinCorrective c;
    c.name = model.nodes()[node].name + " bulge";
    c.node = node;
    c.parent = model.nodes()[node].parent;
    c.from = 0;
    c.to = to * kPi / 180;
    c.offsets.assign(skin.vertex_count(), Vec3{});
    c.normal_offsets.assign(skin.vertex_count(), Vec3{});
    for (int v = 0; v < skin.vertex_count(); ++v) {
      if (skin.joint_indices[v][0] != node || skin.weights[v][0] < 0.5f) continue;
      const Vec3 local = Inverse(skin.joints[node].bind).Apply(skin.mesh.positions[v]);
      if (local.y > 0.04f) continue;
      c.offsets[v] = skin.mesh.normals[v] * swell;
      c.normal_offsets[v] = Vec3{0, 0.3f, 0};
    }
    skin.correctives.push_back(std::move(c));
  }
  return skin;
}

TEST_F(BlendedSkinTest, TheShaderAddsCorrectiveShapesAsSkinVertices) {
  const Skin plain = BlendedSkin(*rigid_skin_, kBand);
  const Skin skin = CorrectedSkin(plain, *model_);
  std::string why;
  ASSERT_TRUE(ValidateSkin(skin, *model_, &why)) << why;
  HandRenderer corrected, uncorrected;
  ASSERT_FALSE(corrected.Init(*model_, *meshes_, &skin).HasErrors());
  ASSERT_FALSE(uncorrected.Init(*model_, *meshes_, &plain).HasErrors());
  for (float wrist : {0.f, 40.f, 80.f}) {
    for (bool mirrored : {false, true}) {
      Phase phase = BentPose();
      phase[Dof::kWristX] = wrist;
      phase[Dof::kIndex1x] = 90;
      const std::string name = "corrected_wrist_" + std::to_string(static_cast<int>(wrist)) +
                               (mirrored ? "_mirrored" : "");
      RenderOptions options;
      options.mirror = mirrored;
      const std::vector<Transform> nodes = Pose(phase);
      const Camera camera = Framing(nodes, View::kSide, mirrored);
      const Image gpu = Render(&corrected, nodes, options, camera);
      // The CPU's skinning of the same, drawn as one rigid mesh.
      std::vector<Mesh> one_mesh(model_->node_count());
      one_mesh[0].indices = skin.mesh.indices;
      SkinVerticesAt(skin, rest_->data(), nodes.data(), &one_mesh[0].positions,
                     &one_mesh[0].normals);
      HandRenderer rigid;
      ASSERT_FALSE(rigid.Init(*model_, one_mesh).HasErrors());
      const Image cpu =
          Render(&rigid, std::vector<Transform>(model_->node_count()), options, camera);
      testing::SaveForLooking(name + "_gpu", gpu);
      const Match m = Measure(gpu, cpu);
      EXPECT_TRUE(m.ok()) << name << ": " << m;
      // The shapes show (the index always, at 90 degrees), and grow with
      // the wrist.
      const Match without = Measure(gpu, Render(&uncorrected, nodes, options, camera));
      EXPECT_FALSE(without.ok()) << name << " against the skin without them: " << without;
      std::printf("%s: %s; without the shapes %s\n", name.c_str(), Describe(m).c_str(),
                  Describe(without).c_str());
    }
  }
}

TEST_F(BlendedSkinTest, TheComparisonTellsLinearBlendingApart) {
  Image gpu, cpu;
  RenderBoth(BentPose(), Blend::kLinear, {}, &gpu, &cpu);
  testing::SaveForLooking("blended_bent_linear_cpu", cpu);
  const Match m = Measure(gpu, cpu);
  EXPECT_FALSE(m.ok()) << m;
  std::printf("linear blending: %s\n", Describe(m).c_str());
}

TEST_F(BlendedSkinTest, TheShaderFlipsAntipodalQuaternions) {
  // The random pose whose joints most often blend across hemispheres.
  const Skin skin = BlendedSkin(*rigid_skin_, kWideBand);
  const std::vector<Phase> poses = RandomPoses(300, 5);
  int best = -1, most = 0;
  std::vector<Transform> joints(skin.joint_count());
  for (size_t i = 0; i < poses.size(); ++i) {
    const std::vector<Transform> nodes = Pose(poses[i]);
    PoseSkinJoints(skin, rest_->data(), nodes.data(), joints.data());
    const int n = AntipodalVertices(skin, joints);
    if (n > most) most = n, best = static_cast<int>(i);
  }
  ASSERT_GE(best, 0) << "no pose blends across hemispheres";
  std::printf("pose %d: %d of %d vertices blend across hemispheres\n", best, most,
              skin.vertex_count());
  // The skin matches from every side; leaving the quaternions unflipped
  // shows from at least one (the blended joints may hide behind the palm).
  int caught = 0;
  for (View view : {View::kViewer, View::kSigner, View::kSide, View::kTop}) {
    const std::string name = "antipodal_" + std::string(ViewName(view));
    Image gpu, cpu, unflipped;
    RenderBoth(poses[best], Blend::kSkinVertices, {}, &gpu, &cpu, view, kWideBand);
    RenderBoth(poses[best], Blend::kDualQuaternionsUnflipped, {}, &gpu, &unflipped, view,
               kWideBand);
    testing::SaveForLooking(name + "_gpu", gpu);
    testing::SaveForLooking(name + "_unflipped_cpu", unflipped);
    const Match m = Measure(gpu, cpu);
    EXPECT_TRUE(m.ok()) << name << ": " << m;
    const Match wrong = Measure(gpu, unflipped);
    std::printf("%s: %s, unflipped %s\n", name.c_str(), Describe(m).c_str(),
                Describe(wrong).c_str());
    if (!wrong.ok()) ++caught;
  }
  EXPECT_GE(caught, 2);
}

TEST_F(BlendedSkinTest, ATintFadesAcrossTheJointsAroundItsNode) {
  // The index's middle phalanx tinted red: the skin of the fingertip that
  // leans on it turns partly red near the joint, fading toward the tip.
  const Skin skin = BlendedSkin(*rigid_skin_, kBand);
  HandRenderer renderer;
  ASSERT_FALSE(renderer.Init(*model_, *meshes_, &skin).HasErrors());
  const int middle = model_->FindNode("index_2"), tip = model_->FindNode("index_3");
  const std::vector<Transform> nodes = Pose(Phase{});
  const Image plain = Render(&renderer, nodes);
  renderer.SetTint(middle, {1, 0, 0, 1});
  const Image tinted = Render(&renderer, nodes);
  testing::SaveForLooking("tint_index_2_blended", tinted);

  // At rest the finger points up (-y on the screen): find the rows of the
  // middle phalanx's top (its joint with the tip) and of the tip's top.
  const Camera camera = Framing(nodes, View::kViewer, false);
  const glm::mat4 view_projection = camera.ProjectionMatrix(1) * camera.ViewMatrix();
  const auto row_of = [&](Vec3 p) {
    const glm::vec4 clip = view_projection * glm::vec4(p.x, p.y, p.z, 1);
    return (0.5f - clip.y / clip.w * 0.5f) * kSize;
  };
  const auto column_of = [&](Vec3 p) {
    const glm::vec4 clip = view_projection * glm::vec4(p.x, p.y, p.z, 1);
    return (clip.x / clip.w * 0.5f + 0.5f) * kSize;
  };
  const Vec3 joint = nodes[tip].t;
  const float joint_row = row_of(joint);
  const int column = static_cast<int>(column_of(joint));
  // The green lost to the tint along the finger's axis, row by row above
  // the joint (red keeps or gains, green and blue drop); with the rigid
  // skin the tint stops at the joint.
  const Image rigid_plain = Render(skinned_, nodes);
  skinned_->SetTint(middle, {1, 0, 0, 1});
  const Image rigid = Render(skinned_, nodes);
  skinned_->ClearTints();
  std::vector<int> drop, rigid_drop;
  for (int dy = 0; dy < 20; ++dy) {
    const int y = static_cast<int>(joint_row) - dy;
    drop.push_back(plain.Pixel(column, y)[1] - tinted.Pixel(column, y)[1]);
    rigid_drop.push_back(rigid_plain.Pixel(column, y)[1] - rigid.Pixel(column, y)[1]);
  }
  std::string profile;
  for (int d : drop) profile += std::to_string(d) + " ";
  std::printf("green lost above the joint, row by row: %s\n", profile.c_str());
  EXPECT_GT(drop[0], 100) << profile;  // Fully red at the joint.
  int partial = 0;
  for (int dy = 3; dy < 20; ++dy) {
    EXPECT_LE(drop[dy], drop[dy - 1] + 2) << "row " << dy << ": " << profile;
    if (drop[dy] >= 10 && drop[dy] <= 100) ++partial;
    EXPECT_LE(rigid_drop[dy], 2) << "rigid skin, row " << dy;
  }
  EXPECT_GE(partial, 5) << profile;   // A fade, not a step.
  EXPECT_LE(drop[19], 2) << profile;  // Gone past the band.
}

}  // namespace
}  // namespace dactyl::gl
