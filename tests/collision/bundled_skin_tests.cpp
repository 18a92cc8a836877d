// SPDX-License-Identifier: MIT
// The bundled skinned hand (assets/hand/skin.glb, docs/hand-meshes.md): one
// closed surface bound to the model's nodes, which follows the collision
// capsules within 1.5 mm at rest and in every hold of both bundled
// alphabets, and does not collapse at the limits of any DOF.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <utility>

#include "dactyl/collision/collision.h"
#include "dactyl/collision/skin_fit.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"
#include "test_util.h"

namespace dactyl {
namespace {

class BundledSkinTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Result<HandModel> model = LoadHandModel(testing::SourcePath("assets/hand/hand.json"));
    ASSERT_TRUE(model.ok()) << model.problems.ToString();
    model_ = new HandModel(std::move(*model.value));
    Result<Skin> skin = LoadGltfSkin(testing::SourcePath("assets/hand/skin.glb"), *model_, nullptr);
    ASSERT_TRUE(skin.ok()) << skin.problems.ToString();
    skin_ = new Skin(std::move(*skin.value));
    rest_ = Fk(Phase{});
  }
  static void TearDownTestSuite() {
    delete model_;
    delete skin_;
  }
  static std::vector<Transform> Fk(const Phase& phase) {
    std::vector<Transform> nodes(model_->node_count());
    ComputeForwardKinematics(*model_, phase, nodes.data(), model_->node_count());
    return nodes;
  }
  // The skin's vertices and normals at `nodes`.
  static void Pose(const std::vector<Transform>& nodes, std::vector<Vec3>* positions,
                   std::vector<Vec3>* normals) {
    SkinVerticesAt(*skin_, rest_.data(), nodes.data(), positions, normals);
  }
  static double Volume(const std::vector<Vec3>& p) {
    double v = 0;
    const std::vector<uint32_t>& idx = skin_->mesh.indices;
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
      const Vec3 a = p[idx[t]], b = p[idx[t + 1]], c = p[idx[t + 2]];
      v += (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
            a.z * (b.x * c.y - b.y * c.x)) /
           6.0;
    }
    return v;
  }

  static HandModel* model_;
  static Skin* skin_;
  static std::vector<Transform> rest_;
};
HandModel* BundledSkinTest::model_ = nullptr;
Skin* BundledSkinTest::skin_ = nullptr;
std::vector<Transform> BundledSkinTest::rest_;

TEST_F(BundledSkinTest, IsOneClosedSurfaceOfTenToSixtyThousandTriangles) {
  const Mesh& mesh = skin_->mesh;
  EXPECT_GE(mesh.triangle_count(), 10000);
  EXPECT_LE(mesh.triangle_count(), 60000);
  // Closed and consistently wound: every edge once each way.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      ++directed[{mesh.indices[t + e], mesh.indices[t + (e + 1) % 3]}];
    }
  }
  int unmatched = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    unmatched += count != 1 || back == directed.end() || back->second != 1;
  }
  EXPECT_EQ(unmatched, 0);
  // Facing outward: a positive volume, about a hand and a forearm's
  // (0.35 to 1 litre).
  const double litres = Volume(mesh.positions) * 1000;
  EXPECT_GT(litres, 0.35);
  EXPECT_LT(litres, 1.0);
}

TEST_F(BundledSkinTest, IsBoundToTheModelsNodesByAtMostFourNormalisedWeights) {
  ASSERT_EQ(skin_->joint_count(), model_->node_count());
  for (int j = 0; j < skin_->joint_count(); ++j) {
    EXPECT_EQ(skin_->joints[j].name, model_->nodes()[j].name);
    EXPECT_EQ(skin_->joints[j].node, j);
  }
  int blended = 0;
  for (int v = 0; v < skin_->vertex_count(); ++v) {
    float sum = 0;
    int used = 0;
    for (float w : skin_->weights[v]) {
      EXPECT_GE(w, 0);
      sum += w;
      used += w > 0;
    }
    ASSERT_NEAR(sum, 1, 1e-4) << "vertex " << v;
    blended += used > 1;
  }
  // Smooth across the joints: a good share of the vertices is blended.
  EXPECT_GT(blended, skin_->vertex_count() / 10);
  EXPECT_EQ(skin_->colors.size(), skin_->mesh.positions.size());  // The nails.
}

// What the sweep calls touching is what the viewer sees touching.
TEST_F(BundledSkinTest, CapsulesLieWithinOneAndAHalfMillimetresOfTheSkinInEveryHold) {
  const CollisionModel collisions(*model_);
  const std::vector<int> tint_nodes = TintNodes(*skin_);
  std::vector<std::pair<std::string, Phase>> poses = {{"rest", Phase{}}};
  for (const char* name : {"international", "german"}) {
    const Result<Alphabet> a = LoadAlphabet(testing::SourcePath(std::string("alphabets/") + name));
    ASSERT_TRUE(a.ok());
    for (const Letter& letter : a.value->letters) {
      poses.push_back({std::string(name) + " " + letter.name,
                       letter.gesture.phases[letter.gesture.HoldIndex()]});
    }
  }
  ASSERT_EQ(poses.size(), 1u + 26u + 31u);
  std::vector<Vec3> positions, normals;
  for (const auto& [name, phase] : poses) {
    const std::vector<Transform> nodes = Fk(phase);
    Pose(nodes, &positions, &normals);
    const std::vector<CapsuleFit> fits =
        MeasureSkinFit(collisions, *skin_, tint_nodes, nodes.data(), positions, normals);
    ASSERT_EQ(fits.size(), collisions.capsules().size());
    for (const CapsuleFit& fit : fits) {
      const std::string& capsule = collisions.capsules()[fit.capsule].name;
      EXPECT_LE(fit.worst(), kSkinFitTolerance)
          << name << ": " << capsule << " " << fit.skin_to_capsule * 1000 << " mm / "
          << fit.capsule_to_skin * 1000 << " mm";
      // Each capsule stands for some skin, and is measured.
      EXPECT_GE(fit.skin_vertices, 40) << name << ": " << capsule;
      EXPECT_GE(fit.surface_samples, 2) << name << ": " << capsule;
    }
  }
}

// At both limits of every DOF of the fingers and of the thumb's MCP and IP
// (the others at rest) the skin keeps its volume: the change is within 3 %
// of the volume of the digit that moves (its capsules'; measured -1.8 % to
// +2.0 %). Linear blending loses 5-6 % at the thumb's IP and a PIP bent
// past 90 degrees, so the test fails when SkinVertices blends linearly.
// The wrist's and the thumb's CMC
// DOFs are not held to it: their wide fillets fold (docs/hand-meshes.md,
// Limits).
TEST_F(BundledSkinTest, NoDigitJointCollapsesAtTheLimitsOfItsDofs) {
  const CollisionModel collisions(*model_);
  const double rest_volume = Volume(skin_->mesh.positions);
  std::vector<Vec3> positions, normals;
  int checked = 0;
  double least = 0, most = 0;
  for (int dof = 0; dof < kDofCount; ++dof) {
    const std::string_view group = GetDofInfo(dof).group;
    if (group == "Hand" || group == "Wrist" || (group == "Thumb" && dof != int(Dof::kThumb2x))) {
      continue;
    }
    // The digit that moves: the node the DOF turns first and its children.
    int first = -1;
    for (int node = 0; node < model_->node_count() && first < 0; ++node) {
      for (int c = model_->channel_begin(node); c < model_->channel_begin(node + 1); ++c) {
        if (model_->channels()[c].dof == dof) first = node;
      }
    }
    ASSERT_GE(first, 0);
    double digit_volume = 0;
    for (const CollisionCapsule& c : collisions.capsules()) {
      int n = c.node;
      while (n >= 0 && n != first) n = model_->nodes()[n].parent;
      if (n < 0) continue;
      const Vec3 axis = c.b - c.a;
      const double r = c.radius, len = std::sqrt(Dot(axis, axis));
      digit_volume += M_PI * r * r * len + 4.0 / 3.0 * M_PI * r * r * r;
    }
    for (float value : {GetDofInfo(dof).min, GetDofInfo(dof).max}) {
      Phase phase;
      phase[dof] = value;
      Pose(Fk(phase), &positions, &normals);
      const double change = (Volume(positions) - rest_volume) / digit_volume;
      EXPECT_LT(std::abs(change), 0.03)
          << GetDofInfo(dof).name << " = " << value << ": " << change * 100 << " %";
      least = std::min(least, change);
      most = std::max(most, change);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * 13);
  std::printf("the moving digit's volume changes by %+.1f %% to %+.1f %%\n", least * 100,
              most * 100);
}

// The corrective shapes at the heel's limits (docs/hand-meshes.md): at
// each shape's pose less skin passes into the bones of the wrist (the
// capsules of the forearm and the palm, by more than 1 mm) than without
// it: at the wrist's limits at most two thirds as much (measured 140
// vertices against 356 at 80 degrees, 7 against 321 at -70), where the
// thumb crosses the palm less (71 against 76). The volume changes by
// -1.8 % to -0.3 % of the whole skin's (without them -0.5 % to -0.1 %).
TEST_F(BundledSkinTest, TheHeelsCorrectiveShapesKeepTheSkinOutOfTheWristsBones) {
  ASSERT_EQ(skin_->correctives.size(), 3u);
  Skin plain = *skin_;
  plain.correctives.clear();
  const CollisionModel collisions(*model_);
  const int palm = model_->FindNode("palm"), forearm = model_->FindNode("forearm");
  const double rest_volume = Volume(skin_->mesh.positions);
  for (const auto& [dof, value, most] :
       {std::tuple{Dof::kWristX, 80.f, 2 / 3.0}, std::tuple{Dof::kWristX, -70.f, 2 / 3.0},
        std::tuple{Dof::kThumb1x, 60.f, 1.0}}) {
    Phase phase;
    phase[dof] = value;
    const std::vector<Transform> nodes = Fk(phase);
    auto sunk = [&](const Skin& skin, double* volume) {
      std::vector<Vec3> p;
      SkinVerticesAt(skin, rest_.data(), nodes.data(), &p, nullptr);
      *volume = Volume(p) / rest_volume - 1;
      int count = 0;
      for (const Vec3& v : p) {
        for (const CollisionCapsule& c : collisions.capsules()) {
          if (c.node != palm && c.node != forearm) continue;
          const Vec3 a = nodes[c.node].Apply(c.a), b = nodes[c.node].Apply(c.b);
          if (std::sqrt(SegmentDistanceSquared(v, v, a, b)) < c.radius - 0.001f) {
            ++count;
            break;
          }
        }
      }
      return count;
    };
    double volume = 0, plain_volume = 0;
    const int with = sunk(*skin_, &volume), without = sunk(plain, &plain_volume);
    const std::string name =
        std::string(GetDofInfo(int(dof)).name) + " " + std::to_string(static_cast<int>(value));
    std::printf(
        "%s: %d vertices sunk into the wrist's bones with the shapes, %d without; "
        "volume %+.2f %% with, %+.2f %% without\n",
        name.c_str(), with, without, volume * 100, plain_volume * 100);
    EXPECT_LT(with, without) << name;
    EXPECT_LE(with, most * without) << name;
    EXPECT_LT(std::abs(volume), 0.02) << name;
  }
}

// How many edges between two triangles of the thumb's web with the palm
// (each vertex bound more than 10 % to the palm and to the thumb's nodes)
// fold by more than 40 degrees in `positions`.
int SharpWebEdges(const Skin& skin, const HandModel& model, const std::vector<Vec3>& positions) {
  const int palm = model.FindNode("palm"), thumb = model.FindNode("thumb_1");
  const std::vector<int> nodes = TintNodes(skin);
  auto in_web = [&](uint32_t v) {
    float on_palm = 0, on_thumb = 0;
    for (int k = 0; k < kMaxSkinInfluences; ++k) {
      int n = nodes[skin.joint_indices[v][k]];
      if (n == palm) on_palm += skin.weights[v][k];
      while (n >= 0 && n != thumb) n = model.nodes()[n].parent;
      if (n == thumb) on_thumb += skin.weights[v][k];
    }
    return on_palm > 0.1f && on_thumb > 0.1f;
  };
  const std::vector<uint32_t>& ix = skin.mesh.indices;
  std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> edges;
  for (size_t t = 0; t + 2 < ix.size(); t += 3) {
    if (!in_web(ix[t]) || !in_web(ix[t + 1]) || !in_web(ix[t + 2])) continue;
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = ix[t + e], b = ix[t + (e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  }
  // A triangle squeezed to nothing has no normal: its edges count as sharp.
  auto normal = [&](size_t t) {
    const Vec3 a = positions[ix[t]], b = positions[ix[t + 1]], c = positions[ix[t + 2]];
    const Vec3 n = Cross(b - a, c - a);
    const float length = Length(n);
    return length > 1e-12f ? n * (1 / length) : Vec3{0, 0, 0};
  };
  int sharp = 0;
  for (const auto& [edge, faces] : edges) {
    if (faces.size() == 2 &&
        !(Dot(normal(faces[0]), normal(faces[1])) >= std::cos(40 * 3.14159265 / 180)))
      ++sharp;
  }
  return sharp;
}

TEST_F(BundledSkinTest, TheThumbsShapeKeepsItsWebFromCrumplingAcrossThePalm) {
  // Flexed across the palm, the thumb drags the web between it and the
  // index over the palm; blended alone, that skin crumples into a faceted
  // patch. The shape relaxes it over the posed implicit hand (measured: 32
  // to 51 % of the sharp edges without it, where moving it only onto the
  // surface left 96 %).
  Skin plain = *skin_;
  plain.correctives.clear();
  for (const float flexion : {20.f, 40.f, 60.f}) {
    Phase phase;
    phase[Dof::kThumb1x] = flexion;
    const std::vector<Transform> nodes = Fk(phase);
    std::vector<Vec3> with, without;
    SkinVerticesAt(*skin_, rest_.data(), nodes.data(), &with, nullptr);
    SkinVerticesAt(plain, rest_.data(), nodes.data(), &without, nullptr);
    const int sharp = SharpWebEdges(*skin_, *model_, with);
    const int plain_sharp = SharpWebEdges(plain, *model_, without);
    std::printf("thumb_1x %.0f: %d sharp edges in the web with the shapes, %d without\n", flexion,
                sharp, plain_sharp);
    EXPECT_GT(plain_sharp, 50) << flexion;  // The measure sees the crumpling.
    EXPECT_LE(sharp, 0.7 * plain_sharp) << flexion;
  }
}

}  // namespace
}  // namespace dactyl
