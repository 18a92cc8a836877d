// SPDX-License-Identifier: MIT
// BuildSkinnedGltf: one skinned mesh, one skin, the joints' animation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_export.h"
#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "gltf_accessor.h"
#include "skinned_export_fixture.h"
#include "test_util.h"

namespace dactyl {
namespace {

using nlohmann::json;

void ExpectNear(Vec3 a, Vec3 b, float tolerance, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tolerance) << what;
  EXPECT_NEAR(a.y, b.y, tolerance) << what;
  EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

class GltfSkinnedExportTest : public testing::SkinnedExportFixture {
 protected:
  GltfAsset Export(const std::string& text, GltfOptions options = {}) {
    timeline_ = Spell(text, alphabet_).timeline;
    return BuildSkinnedGltf(model_, skin_, timeline_, text, options);
  }
  static float At(const json& g, const GltfAsset& asset, int a, size_t i, int c, int n) {
    return testing::AccessorFloat(g, asset, a, i, c, n);
  }
  // The joints' model-space placements from the exported nodes: their
  // default TRS, or the animation's values at sample `sample` (-1: none).
  std::vector<Transform> Placements(const json& g, const GltfAsset& asset, int sample) const {
    return testing::JointPlacements(g, asset, skin_, 0, sample);
  }
  // Joint j's placement at time t by PoseSkinJoints.
  std::vector<Transform> Reference(float t) const {
    Phase pose;
    SampleTimeline(timeline_, t, &pose);
    return PosedJoints(pose);
  }
  Vec3 Fingertip(const std::vector<Transform>& placements) const {
    const int j = model_.FindNode("index_3");
    return placements[j].Apply({0, model_.nodes()[j].length, 0});
  }

  Timeline timeline_;
};

TEST_F(GltfSkinnedExportTest, HoldsOneMeshOneSkinAndTheJoints) {
  const GltfAsset asset = Export("Hello", {30, false, "test"});
  const json g = json::parse(asset.json);
  ASSERT_EQ(g["meshes"].size(), 1u);
  ASSERT_EQ(g["skins"].size(), 1u);
  const int joints = skin_.joint_count();
  EXPECT_EQ(joints, 17);
  EXPECT_EQ(asset.joints, joints);
  ASSERT_EQ(g["skins"][0]["joints"].size(), static_cast<size_t>(joints));
  ASSERT_EQ(g["nodes"].size(), static_cast<size_t>(joints + 2));
  EXPECT_EQ(g["nodes"][0]["name"], "test");
  EXPECT_EQ(g["nodes"][0]["children"], json::array({1}));  // The forearm.
  for (int j = 0; j < joints; ++j) {
    EXPECT_EQ(g["nodes"][g["skins"][0]["joints"][j].get<int>()]["name"], skin_.joints[j].name);
  }
  // The mesh's node is the joint root's sibling, at the scene's root.
  const json& mesh_node = g["nodes"][joints + 1];
  EXPECT_EQ(mesh_node["mesh"], 0);
  EXPECT_EQ(mesh_node["skin"], 0);
  EXPECT_FALSE(mesh_node.contains("rotation"));
  EXPECT_EQ(g["scenes"][0]["nodes"], json::array({0, joints + 1}));

  const json& attributes = g["meshes"][0]["primitives"][0]["attributes"];
  for (const char* name : {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"}) {
    EXPECT_TRUE(attributes.contains(name)) << name;
  }
  EXPECT_FALSE(attributes.contains("COLOR_0"));
  const json& joint_accessor = g["accessors"][attributes["JOINTS_0"].get<int>()];
  EXPECT_EQ(joint_accessor["componentType"], 5121);  // UNSIGNED_BYTE.
  EXPECT_EQ(joint_accessor["type"], "VEC4");
  EXPECT_EQ(joint_accessor["count"].get<int>(), skin_.vertex_count());
  const int weights = attributes["WEIGHTS_0"];
  EXPECT_EQ(g["accessors"][weights]["componentType"], 5126);
  for (int v = 0; v < skin_.vertex_count(); v += 97) {
    float sum = 0;
    for (int c = 0; c < 4; ++c) sum += At(g, asset, weights, v, c, 4);
    EXPECT_FLOAT_EQ(sum, 1) << "vertex " << v;
  }
  // The same sampling, extras and material as the segments export.
  ASSERT_EQ(g["animations"].size(), 1u);
  const json& anim = g["animations"][0];
  EXPECT_EQ(asset.samples, static_cast<int>(std::ceil(timeline_.Duration() * 30)) + 1);
  EXPECT_FLOAT_EQ(asset.duration, timeline_.Duration());
  EXPECT_GE(anim["channels"].size(), 15u);
  for (const json& ch : anim["channels"]) {
    EXPECT_GE(ch["target"]["node"].get<int>(), 1);
    EXPECT_LE(ch["target"]["node"].get<int>(), joints);
  }
  ASSERT_EQ(anim["extras"]["letters"].size(), 5u);
  EXPECT_EQ(anim["extras"]["letters"][1]["text"], "e");
  EXPECT_EQ(anim["extras"]["hand"], "right");
  EXPECT_EQ(g["materials"][0]["name"], "skin");
  EXPECT_EQ(g["buffers"][0]["byteLength"].get<size_t>(), asset.bin.size());
}

TEST_F(GltfSkinnedExportTest, TheInverseBindMatricesInvertTheBindPlacements) {
  const GltfAsset asset = Export("A");
  const json g = json::parse(asset.json);
  const std::vector<Transform> bind = Placements(g, asset, -1);
  const int ibm = g["skins"][0]["inverseBindMatrices"];
  for (int j = 0; j < skin_.joint_count(); ++j) {
    ExpectNear(bind[j].t, skin_.joints[j].bind.t, 1e-6f, skin_.joints[j].name);
    float m[16];
    for (int c = 0; c < 16; ++c) m[c] = At(g, asset, ibm, j, c, 16);
    EXPECT_EQ(m[3], 0);
    EXPECT_EQ(m[15], 1);
    const Transform inverse{
        {m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}, {m[12], m[13], m[14]}};
    const Transform identity = inverse * skin_.joints[j].bind;
    ExpectNear(identity.x, {1, 0, 0}, 1e-5f, skin_.joints[j].name);
    ExpectNear(identity.y, {0, 1, 0}, 1e-5f, skin_.joints[j].name);
    ExpectNear(identity.t, {0, 0, 0}, 1e-6f, skin_.joints[j].name);
  }
}

TEST_F(GltfSkinnedExportTest, PosingByTheExportedRotationsReproducesPoseSkinJoints) {
  const GltfAsset asset = Export("Lb");
  const json g = json::parse(asset.json);
  const int input = g["animations"][0]["samplers"][0]["input"];
  for (int sample : {asset.samples / 4, asset.samples / 2, asset.samples - 1}) {
    const float t = At(g, asset, input, sample, 0, 1);
    const std::vector<Transform> exported = Placements(g, asset, sample);
    const std::vector<Transform> reference = Reference(t);
    ExpectNear(Fingertip(exported), Fingertip(reference), 1e-4f, "at " + std::to_string(t));
    for (int j = 0; j < skin_.joint_count(); ++j) {
      ExpectNear(exported[j].t, reference[j].t, 1e-4f, skin_.joints[j].name);
      ExpectNear(exported[j].y, reference[j].y, 1e-4f, skin_.joints[j].name);
    }
  }
  // It moves: the joints are elsewhere at the end than at a quarter.
  const std::vector<Transform> quarter = Placements(g, asset, asset.samples / 4);
  const std::vector<Transform> end = Placements(g, asset, asset.samples - 1);
  float moved = 0;
  for (int j = 0; j < skin_.joint_count(); ++j) {
    moved += std::fabs(quarter[j].t.x - end[j].t.x) + std::fabs(quarter[j].t.y - end[j].t.y) +
             std::fabs(quarter[j].t.z - end[j].t.z);
  }
  EXPECT_GT(moved, 0.01f);
}

TEST_F(GltfSkinnedExportTest, ALeftHandIsTheRightOneMirrored) {
  const GltfAsset right_asset = Export("A");
  const GltfAsset left_asset = Export("A", {60, true, "left"});
  const json right = json::parse(right_asset.json);
  const json left = json::parse(left_asset.json);
  EXPECT_EQ(left["animations"][0]["extras"]["hand"], "left");
  for (int j = 1; j <= skin_.joint_count(); ++j) {
    const json& r = right["nodes"][j];
    const json& l = left["nodes"][j];
    EXPECT_FLOAT_EQ(l["translation"][0].get<float>(), -r["translation"][0].get<float>());
    EXPECT_FLOAT_EQ(l["translation"][1].get<float>(), r["translation"][1].get<float>());
    EXPECT_NEAR(l["rotation"][0].get<float>(), r["rotation"][0].get<float>(), 1e-6);
    EXPECT_NEAR(l["rotation"][1].get<float>(), -r["rotation"][1].get<float>(), 1e-6);
    EXPECT_NEAR(l["rotation"][2].get<float>(), -r["rotation"][2].get<float>(), 1e-6);
    EXPECT_NEAR(l["rotation"][3].get<float>(), r["rotation"][3].get<float>(), 1e-6);
  }
  const int pos = right["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  EXPECT_FLOAT_EQ(left["accessors"][pos]["min"][0].get<float>(),
                  -right["accessors"][pos]["max"][0].get<float>());
  // Posed, the left fingertip is the right one mirrored; the bind matrices
  // still invert the (mirrored) joints.
  const int sample = left_asset.samples / 2;
  const Vec3 r = Fingertip(Placements(right, right_asset, sample));
  const Vec3 l = Fingertip(Placements(left, left_asset, sample));
  ExpectNear(l, {-r.x, r.y, r.z}, 1e-5f, "the mirrored fingertip");
  const std::vector<Transform> bind = Placements(left, left_asset, -1);
  const int ibm = left["skins"][0]["inverseBindMatrices"];
  for (int j = 0; j < skin_.joint_count(); ++j) {
    float m[16];
    for (int c = 0; c < 16; ++c) m[c] = At(left, left_asset, ibm, j, c, 16);
    const Transform inverse{
        {m[0], m[1], m[2]}, {m[4], m[5], m[6]}, {m[8], m[9], m[10]}, {m[12], m[13], m[14]}};
    const Transform identity = inverse * bind[j];
    ExpectNear(identity.z, {0, 0, 1}, 1e-5f, skin_.joints[j].name);
    ExpectNear(identity.t, {0, 0, 0}, 1e-5f, skin_.joints[j].name);
    // A rotation, not a reflection: det = +1.
    const Vec3 a = bind[j].x, b = bind[j].y, c = bind[j].z;
    EXPECT_NEAR(a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
                    a.z * (b.x * c.y - b.y * c.x),
                1, 1e-5);
  }
}

TEST_F(GltfSkinnedExportTest, ARestOnlyAssetHasNoAnimationAndTheSameBytesEachTime) {
  const GltfAsset first = BuildSkinnedGltf(model_, skin_, Timeline{}, "");
  const GltfAsset second = BuildSkinnedGltf(model_, skin_, Timeline{}, "");
  const json g = json::parse(first.json);
  EXPECT_FALSE(g.contains("animations"));
  EXPECT_EQ(first.samples, 0);
  EXPECT_EQ(first.duration, 0);
  EXPECT_EQ(g["skins"].size(), 1u);
  EXPECT_EQ(first.json, second.json);
  EXPECT_EQ(first.bin, second.bin);
  const testing::TempDir temp;
  ASSERT_FALSE(WriteGltf(temp.File("a.glb"), first).HasErrors());
  ASSERT_FALSE(WriteGltf(temp.File("b.glb"), second).HasErrors());
  const std::string a = testing::ReadAll(temp.File("a.glb"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, testing::ReadAll(temp.File("b.glb")));
  // The joints stand in the bind pose.
  const std::vector<Transform> bind = Placements(g, first, -1);
  for (int j = 0; j < skin_.joint_count(); ++j) {
    ExpectNear(bind[j].t, skin_.joints[j].bind.t, 1e-6f, skin_.joints[j].name);
  }
}

TEST_F(GltfSkinnedExportTest, ATextThatIsNotUtf8IsKeptWithReplacementCharacters) {
  // The speller skips the bad bytes; the text in the extras must still be
  // JSON (once an internal error that wrote no file).
  const std::string text =
      "A\xff\xfe"
      "B";
  const GltfAsset asset = Export(text);
  const json g = json::parse(asset.json);
  EXPECT_EQ(g["animations"][0]["extras"]["text"],
            "A\xef\xbf\xbd\xef\xbf\xbd"
            "B");
  EXPECT_EQ(g["animations"][0]["extras"]["letters"].size(), 2u);
}

TEST_F(GltfSkinnedExportTest, VertexColoursBecomeColor0OverAWhiteMaterial) {
  skin_.colors.assign(skin_.vertex_count(), Vec3{0.9f, 0.6f, 1.5f});
  const GltfAsset asset = Export("A");
  const json g = json::parse(asset.json);
  const json& attributes = g["meshes"][0]["primitives"][0]["attributes"];
  ASSERT_TRUE(attributes.contains("COLOR_0"));
  EXPECT_FLOAT_EQ(At(g, asset, attributes["COLOR_0"], 3, 2, 3), 1);  // Clamped.
  EXPECT_EQ(g["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][1], 1.0);
}

// The skin's corrective shapes as one wrist shape: the palm's first
// vertices moved 5 mm along z as the wrist flexes to 80 degrees.
void AddWristShape(const HandModel& model, Skin* skin) {
  SkinCorrective c;
  c.name = "wrist_x 80";
  c.node = model.FindNode("palm");
  c.parent = model.nodes()[c.node].parent;
  c.from = 0;
  c.to = 80 * 3.14159265f / 180;
  c.offsets.assign(skin->vertex_count(), Vec3{});
  c.normal_offsets.assign(skin->vertex_count(), Vec3{});
  for (int v = 0; v < 50; ++v) {
    c.offsets[v] = {0, 0, 0.005f};
    c.normal_offsets[v] = {0, 0.1f, 0};
  }
  skin->correctives.push_back(std::move(c));
}

// The glb of `asset` as bytes.
std::string GlbOf(const GltfAsset& asset) {
  const testing::TempDir temp;
  EXPECT_FALSE(WriteGltf(temp.File("a.glb"), asset).HasErrors());
  return testing::ReadAll(temp.File("a.glb"));
}

TEST_F(GltfSkinnedExportTest, CorrectiveShapesAreMorphTargetsWithAnimatedWeights) {
  AddWristShape(model_, &skin_);
  const GltfAsset asset = Export("PQ");  // P and Q bend the wrist.
  const json g = json::parse(asset.json);
  const json& mesh = g["meshes"][0];
  ASSERT_EQ(mesh["primitives"][0]["targets"].size(), 1u);
  EXPECT_EQ(mesh["weights"], json::array({0.0}));
  EXPECT_EQ(mesh["extras"]["targetNames"], json::array({"wrist_x 80"}));
  const int position = mesh["primitives"][0]["targets"][0]["POSITION"];
  EXPECT_TRUE(g["accessors"][position].contains("min"));  // The validator wants them.
  EXPECT_FLOAT_EQ(At(g, asset, position, 7, 2, 3), 0.005f);
  // The weights channel targets the mesh's node and follows
  // CorrectiveAmounts at every sample.
  const json& animation = g["animations"][0];
  int weights = -1;
  for (const json& channel : animation["channels"]) {
    if (channel["target"]["path"] == "weights") {
      EXPECT_EQ(g["nodes"][int(channel["target"]["node"])]["mesh"], 0);
      weights = animation["samplers"][int(channel["sampler"])]["output"];
    }
  }
  ASSERT_GE(weights, 0);
  const int input = animation["samplers"][0]["input"];
  const size_t samples = g["accessors"][input]["count"];
  EXPECT_EQ(g["accessors"][weights]["count"], samples);
  float most = 0;
  for (size_t s = 0; s < samples; ++s) {
    const float t = At(g, asset, input, s, 0, 1);
    Phase pose;
    SampleTimeline(timeline_, t, &pose);
    std::vector<Transform> now(model_.node_count());
    ComputeForwardKinematics(model_, pose, now.data(), model_.node_count());
    float amount = 0;
    CorrectiveAmounts(skin_, rest_.data(), now.data(), &amount);
    EXPECT_NEAR(At(g, asset, weights, s, 0, 1), amount, 1e-6) << "sample " << s;
    most = std::max(most, amount);
  }
  EXPECT_GT(most, 0.5f);  // The wrist does bend.
}

TEST_F(GltfSkinnedExportTest, CorrectiveShapesReadBackAsTheyWereWritten) {
  AddWristShape(model_, &skin_);
  const std::string bytes = GlbOf(BuildSkinnedGltf(model_, skin_, Timeline{}, ""));
  const Result<Skin> back = ParseGltfSkin(bytes, "hand.glb", model_, nullptr);
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  ASSERT_EQ(back.value->correctives.size(), 1u);
  const SkinCorrective& c = back.value->correctives[0];
  EXPECT_EQ(c.name, "wrist_x 80");
  EXPECT_EQ(c.node, model_.FindNode("palm"));
  EXPECT_EQ(c.parent, model_.FindNode("forearm"));
  EXPECT_FLOAT_EQ(c.to, skin_.correctives[0].to);
  EXPECT_FLOAT_EQ(c.axis.x, 1);
  ASSERT_EQ(c.offsets.size(), size_t(skin_.vertex_count()));
  EXPECT_FLOAT_EQ(c.offsets[7].z, 0.005f);
  EXPECT_FLOAT_EQ(c.normal_offsets[7].y, 0.1f);
  EXPECT_FLOAT_EQ(c.offsets[70].z, 0);
}

TEST_F(GltfSkinnedExportTest, BadCorrectiveShapesInAFileAreErrors) {
  AddWristShape(model_, &skin_);
  const GltfAsset asset = BuildSkinnedGltf(model_, skin_, Timeline{}, "");
  struct Case {
    const char* what;
    void (*spoil)(json*);
    const char* message;
  };
  const Case cases[] = {
      {"an unknown node",
       [](json* g) { (*g)["meshes"][0]["extras"]["dactyl_correctives"][0]["node"] = "wing"; },
       "no node 'wing' in the hand model"},
      {"no range",
       [](json* g) { (*g)["meshes"][0]["extras"]["dactyl_correctives"][0].erase("to"); },
       "needs a \"node\""},
      {"a flat axis",
       [](json* g) {
         (*g)["meshes"][0]["extras"]["dactyl_correctives"][0]["axis"] = {0, 0, 0};
       },
       "no unit axis"},
      {"a shape too many",
       [](json* g) {
         json& d = (*g)["meshes"][0]["extras"]["dactyl_correctives"];
         d.push_back(d[0]);
       },
       "one morph target each"},
      {"not a list", [](json* g) { (*g)["meshes"][0]["extras"]["dactyl_correctives"] = 3; },
       "not a list"},
  };
  for (const Case& k : cases) {
    GltfAsset spoiled = asset;
    json g = json::parse(asset.json);
    k.spoil(&g);
    spoiled.json = g.dump();
    const Result<Skin> back = ParseGltfSkin(GlbOf(spoiled), "hand.glb", model_, nullptr);
    EXPECT_FALSE(back.ok()) << k.what;
    EXPECT_NE(back.problems.ToString().find(k.message), std::string::npos)
        << k.what << ": " << back.problems.ToString();
    EXPECT_NE(back.problems.ToString().find("hand.glb"), std::string::npos) << k.what;
  }
}

TEST_F(GltfSkinnedExportTest, ProgressCountsTheSamplesAndCanStop) {
  // 1,000 letters: several thousand samples, told every 256 and at the end.
  std::string text;
  for (int i = 0; i < 200; ++i) text += "hello";
  GltfOptions options;
  int64_t last = 0, calls = 0, total = 0;
  options.progress = [&](int64_t done, int64_t all) {
    EXPECT_GT(done, last);
    last = done;
    total = all;
    ++calls;
    return true;
  };
  const GltfAsset asset = Export(text, options);
  EXPECT_EQ(total, asset.samples);
  EXPECT_EQ(last, total);
  EXPECT_EQ(calls, (total + 255) / 256);
  options.progress = [](int64_t done, int64_t) { return done < 512; };
  EXPECT_TRUE(Export(text, options).json.empty());
}

}  // namespace
}  // namespace dactyl
