// SPDX-License-Identifier: MIT
#include "dactyl/export/gltf_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "gltf_accessor.h"
#include "test_util.h"

namespace dactyl {
namespace {

using nlohmann::json;

class GltfExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    meshes_ = *LoadHandMeshes(model_, testing::SourcePath("assets/hand/hand.json")).value;
    alphabet_ = *LoadAlphabet(testing::SourcePath("alphabets/international")).value;
  }
  GltfAsset Export(const std::string& text, GltfOptions options = {}) {
    timeline_ = Spell(text, alphabet_).timeline;
    return BuildGltf(model_, meshes_, timeline_, text, options);
  }
  static float At(const json& g, const GltfAsset& asset, int a, size_t i, int c, int n) {
    return testing::AccessorFloat(g, asset, a, i, c, n);
  }
  HandModel model_;
  std::vector<Mesh> meshes_;
  Alphabet alphabet_;
  Timeline timeline_;
};

TEST_F(GltfExportTest, HoldsTheHierarchyTheMeshesAndTheSpelling) {
  const GltfAsset asset = Export("Hello", {30, false, "test"});
  const json g = json::parse(asset.json);
  EXPECT_EQ(g["asset"]["version"], "2.0");
  ASSERT_EQ(g["nodes"].size(), 17u);
  EXPECT_EQ(g["meshes"].size(), 17u);
  EXPECT_EQ(g["scenes"][0]["nodes"], json::array({0}));  // The forearm.
  EXPECT_EQ(g["nodes"][0]["name"], "forearm");
  size_t children = 0;
  for (const json& n : g["nodes"]) children += n.value("children", json::array()).size();
  EXPECT_EQ(children, 16u);
  EXPECT_EQ(g["buffers"][0]["byteLength"].get<size_t>(), asset.bin.size());
  // The animation lasts exactly the timeline, sampled at 30 Hz plus the end.
  ASSERT_EQ(g["animations"].size(), 1u);
  const json& anim = g["animations"][0];
  EXPECT_FLOAT_EQ(asset.duration, timeline_.Duration());
  EXPECT_EQ(asset.samples, static_cast<int>(std::ceil(timeline_.Duration() * 30)) + 1);
  const int input = anim["samplers"][0]["input"];
  EXPECT_FLOAT_EQ(g["accessors"][input]["max"][0].get<float>(), timeline_.Duration());
  EXPECT_GE(anim["channels"].size(), 15u);  // Every joint that moves turns.
  const json& letters = anim["extras"]["letters"];
  ASSERT_EQ(letters.size(), 5u);
  EXPECT_EQ(letters[1]["text"], "e");
  EXPECT_FLOAT_EQ(letters[1]["hold_start"].get<float>(), timeline_.letters[1].hold_start);
  EXPECT_EQ(anim["extras"]["hand"], "right");
}

TEST_F(GltfExportTest, ATextThatIsNotUtf8IsKeptWithReplacementCharacters) {
  const std::string text =
      "A\xff"
      "B";
  const GltfAsset asset = Export(text);
  const json g = json::parse(asset.json);
  EXPECT_EQ(g["animations"][0]["extras"]["text"],
            "A\xef\xbf\xbd"
            "B");
}

TEST_F(GltfExportTest, TheAnimatedNodesReproduceTheForwardKinematics) {
  const GltfAsset asset = Export("Lb");
  const json g = json::parse(asset.json);
  const json& anim = g["animations"][0];
  // At a sample time, the channels composed down the hierarchy give the
  // runtime's FK of the timeline's pose.
  const size_t sample = static_cast<size_t>(asset.samples / 2);
  const float t = At(g, asset, anim["samplers"][0]["input"], sample, 0, 1);
  Phase pose;
  SampleTimeline(timeline_, t, &pose);
  std::vector<Transform> fk(model_.node_count());
  ComputeForwardKinematics(model_, pose, fk.data(), model_.node_count());
  std::vector<Transform> world(model_.node_count());
  for (int i = 0; i < model_.node_count(); ++i) {
    float q[4], tr[3];
    for (int c = 0; c < 4; ++c) q[c] = g["nodes"][i]["rotation"][c];
    for (int c = 0; c < 3; ++c) tr[c] = g["nodes"][i]["translation"][c];
    for (const json& ch : anim["channels"]) {
      if (ch["target"]["node"] != i) continue;
      const int out = anim["samplers"][ch["sampler"].get<int>()]["output"];
      if (ch["target"]["path"] == "rotation") {
        for (int c = 0; c < 4; ++c) q[c] = At(g, asset, out, sample, c, 4);
      } else {
        for (int c = 0; c < 3; ++c) tr[c] = At(g, asset, out, sample, c, 3);
      }
    }
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1, 1e-5);
    const float x = q[0], y = q[1], z = q[2], w = q[3];
    const Transform local{{1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)},
                          {2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)},
                          {2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)},
                          {tr[0], tr[1], tr[2]}};
    const int parent = model_.nodes()[i].parent;
    world[i] = parent < 0 ? local : world[parent] * local;
    for (const auto& [a, b] : {std::pair{world[i].t, fk[i].t}, std::pair{world[i].y, fk[i].y}}) {
      EXPECT_NEAR(a.x, b.x, 1e-5) << model_.nodes()[i].name;
      EXPECT_NEAR(a.y, b.y, 1e-5) << model_.nodes()[i].name;
      EXPECT_NEAR(a.z, b.z, 1e-5) << model_.nodes()[i].name;
    }
  }
}

TEST_F(GltfExportTest, ALeftHandIsTheRightOneMirrored) {
  const json right = json::parse(Export("A").json);
  const GltfAsset left_asset = Export("A", {60, true, "left"});
  const json left = json::parse(left_asset.json);
  EXPECT_EQ(left["animations"][0]["extras"]["hand"], "left");
  for (size_t i = 0; i < right["nodes"].size(); ++i) {
    const json& r = right["nodes"][i];
    const json& l = left["nodes"][i];
    EXPECT_FLOAT_EQ(l["translation"][0].get<float>(), -r["translation"][0].get<float>());
    EXPECT_FLOAT_EQ(l["translation"][1].get<float>(), r["translation"][1].get<float>());
    EXPECT_FLOAT_EQ(l["rotation"][1].get<float>(), -r["rotation"][1].get<float>());
    EXPECT_FLOAT_EQ(l["rotation"][3].get<float>(), r["rotation"][3].get<float>());
  }
  // Mesh bounds: x mirrored.
  const int pos = right["meshes"][5]["primitives"][0]["attributes"]["POSITION"];
  EXPECT_FLOAT_EQ(left["accessors"][pos]["min"][0].get<float>(),
                  -right["accessors"][pos]["max"][0].get<float>());
}

TEST_F(GltfExportTest, WritesGlbAndGltfWholeOrNotAtAll) {
  const GltfAsset asset = Export("Hi");
  const testing::TempDir temp;
  const std::string& dir = temp.path();
  ASSERT_FALSE(WriteGltf(dir + "/hi.glb", asset).HasErrors());
  const std::string glb = testing::ReadAll(dir + "/hi.glb");
  ASSERT_GT(glb.size(), 20u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  uint32_t total;
  std::memcpy(&total, glb.data() + 8, 4);
  EXPECT_EQ(total, glb.size());
  EXPECT_EQ(total % 4, 0u);
  ASSERT_FALSE(WriteGltf(dir + "/hi.gltf", asset).HasErrors());
  const json g = json::parse(testing::ReadAll(dir + "/hi.gltf"));
  EXPECT_EQ(g["buffers"][0]["uri"], "hi.bin");
  EXPECT_EQ(testing::ReadAll(dir + "/hi.bin").size(), asset.bin.size());
  const Problems bad = WriteGltf(dir + "/hi.obj", asset);
  ASSERT_TRUE(bad.HasErrors());
  EXPECT_NE(bad[0].ToString().find("must end in .glb or .gltf"), std::string::npos);
  const Problems unwritable = WriteGltf(dir + "/no/such/folder/hi.glb", asset);
  ASSERT_TRUE(unwritable.HasErrors());
  EXPECT_NE(unwritable[0].ToString().find(dir + "/no/such/folder/hi.glb"), std::string::npos);
}

TEST(GlbLengthTest, TheLengthFieldsNeverWrapAround) {
  EXPECT_EQ(GlbLength(0, 0), 28u);
  EXPECT_EQ(GlbLength(5, 8), 12u + 8 + 8 + 8 + 8);
  EXPECT_EQ(GlbLength(0xFFFFFFFFull - 28, 0), 0u) << "the padded JSON goes past 4 GiB";
  EXPECT_EQ(GlbLength(0xFFFFFFFFull - 31, 0), 0xFFFFFFFFull - 3);
  // 4 GiB + 16 bytes of buffer wrapped around to a 44-byte file.
  EXPECT_EQ(GlbLength(0, (1ull << 32) + 16), 0u);
  EXPECT_EQ(GlbLength(1ull << 31, 1ull << 31), 0u);
}

TEST_F(GltfExportTest, ProgressCountsTheSamplesAndCanStop) {
  GltfOptions options;
  int64_t last = 0, total = 0;
  options.progress = [&](int64_t done, int64_t all) {
    last = done;
    total = all;
    return true;
  };
  const GltfAsset asset = Export("Hello, World", options);
  EXPECT_EQ(asset.animations, 1);
  EXPECT_EQ(total, asset.samples);
  EXPECT_EQ(last, total);
  options.progress = [](int64_t, int64_t) { return false; };
  EXPECT_TRUE(Export("Hello, World", options).json.empty());
}

}  // namespace
}  // namespace dactyl
