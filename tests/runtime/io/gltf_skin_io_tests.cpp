// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/model/phase.h"
#include "test_util.h"

namespace dactyl {
namespace {

using nlohmann::json;
using testing::TempDir;

// [SECTION] Writing small glTF files

void Put(std::string* bin, const void* data, size_t n) {
  bin->append(static_cast<const char*>(data), n);
}
void PutU32(std::string* s, uint32_t v) { Put(s, &v, 4); }

// A .glb of `doc` (its buffer 0 is `bin`).
std::string Glb(const json& doc, const std::string& bin) {
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  std::string padded = bin;
  while (padded.size() % 4) padded += '\0';
  std::string glb;
  PutU32(&glb, 0x46546C67);
  PutU32(&glb, 2);
  PutU32(&glb, uint32_t(12 + 8 + text.size() + 8 + padded.size()));
  PutU32(&glb, uint32_t(text.size()));
  PutU32(&glb, 0x4E4F534A);
  glb += text;
  PutU32(&glb, uint32_t(padded.size()));
  PutU32(&glb, 0x004E4942);
  glb += padded;
  return glb;
}

// A two-joint hand: joint "palm" at the palm's origin, joint "index_1" at
// index_1's (rest pose, model space), a strip of 6 vertices (3 rows of 2)
// up the y axis: row 0 all palm, row 1 half and half, row 2 all index_1.
struct TwoJointGlb {
  json doc;
  std::string bin;
  std::string bytes() const { return Glb(doc, bin); }
};

constexpr float kIndexX = 0.0213f, kIndexY = 0.24f + 0.0845f;

TwoJointGlb MakeTwoJointGlb(bool short_types = false) {
  TwoJointGlb g;
  std::string& bin = g.bin;
  auto view = [&](size_t offset, size_t length) {
    return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
  };
  json views = json::array(), accessors = json::array();
  // POSITION
  const float rows[3] = {0.25f, 0.30f, 0.36f};
  size_t at = bin.size();
  for (float y : rows) {
    for (float x : {-0.01f, 0.03f}) {
      const float p[3] = {x, y, 0};
      Put(&bin, p, sizeof p);
    }
  }
  views.push_back(view(at, bin.size() - at));
  accessors.push_back({{"bufferView", 0},
                       {"componentType", 5126},
                       {"count", 6},
                       {"type", "VEC3"},
                       {"min", {-0.01, 0.25, 0}},
                       {"max", {0.03, 0.36, 0}}});
  // NORMAL
  at = bin.size();
  for (int v = 0; v < 6; ++v) {
    const float n[3] = {0, 0, 1};
    Put(&bin, n, sizeof n);
  }
  views.push_back(view(at, bin.size() - at));
  accessors.push_back({{"bufferView", 1}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}});
  // JOINTS_0 and WEIGHTS_0
  at = bin.size();
  for (int v = 0; v < 6; ++v) {
    if (short_types) {
      const uint16_t j[4] = {0, 1, 0, 0};
      Put(&bin, j, sizeof j);
    } else {
      const uint8_t j[4] = {0, 1, 0, 0};
      Put(&bin, j, sizeof j);
    }
  }
  views.push_back(view(at, bin.size() - at));
  accessors.push_back({{"bufferView", 2},
                       {"componentType", short_types ? 5123 : 5121},
                       {"count", 6},
                       {"type", "VEC4"}});
  at = bin.size();
  for (int v = 0; v < 6; ++v) {
    const int row = v / 2;
    const float w1 = row == 0 ? 0 : row == 1 ? 0.5f : 1;
    if (short_types) {
      const uint16_t w[4] = {uint16_t(std::lround((1 - w1) * 65535)),
                             uint16_t(std::lround(w1 * 65535)), 0, 0};
      Put(&bin, w, sizeof w);
    } else {
      const float w[4] = {1 - w1, w1, 0, 0};
      Put(&bin, w, sizeof w);
    }
  }
  views.push_back(view(at, bin.size() - at));
  json weights = {{"bufferView", 3},
                  {"componentType", short_types ? 5123 : 5126},
                  {"count", 6},
                  {"type", "VEC4"}};
  if (short_types) weights["normalized"] = true;
  accessors.push_back(weights);
  // Indices: two quads.
  at = bin.size();
  const uint16_t tris[12] = {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4};
  if (short_types) {
    for (uint16_t i : tris) {
      const uint8_t b = uint8_t(i);
      Put(&bin, &b, 1);
    }
  } else {
    Put(&bin, tris, sizeof tris);
  }
  while (bin.size() % 4) bin += '\0';
  views.push_back(view(at, short_types ? 12 : sizeof tris));
  accessors.push_back({{"bufferView", 4},
                       {"componentType", short_types ? 5121 : 5123},
                       {"count", 12},
                       {"type", "SCALAR"}});
  // Inverse bind matrices: translations only.
  at = bin.size();
  const float origins[2][2] = {{0, 0.24f}, {kIndexX, kIndexY}};
  for (const auto& t : origins) {
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -t[0], -t[1], 0, 1};
    Put(&bin, m, sizeof m);
  }
  views.push_back(view(at, bin.size() - at));
  accessors.push_back({{"bufferView", 5}, {"componentType", 5126}, {"count", 2}, {"type", "MAT4"}});
  g.doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 2}}}}},
      {"nodes",
       {{{"name", "palm"}, {"translation", {0, 0.24, 0}}, {"children", {1}}},
        {{"name", "index_1"}, {"translation", {kIndexX, 0.0845, 0}}},
        {{"name", "hand"}, {"mesh", 0}, {"skin", 0}}}},
      {"meshes",
       {{{"name", "strip"},
         {"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"JOINTS_0", 2}, {"WEIGHTS_0", 3}}},
            {"indices", 4}}}}}}},
      {"skins", {{{"joints", {0, 1}}, {"inverseBindMatrices", 5}}}},
      {"accessors", accessors},
      {"bufferViews", views},
      {"buffers", {{{"byteLength", bin.size()}}}},
  };
  return g;
}

class GltfSkinTest : public ::testing::Test {
 protected:
  void SetUp() override { model_ = testing::LoadBundledHand(); }
  Result<Skin> Parse(const std::string& bytes, const HandMap* map = nullptr) {
    return ParseGltfSkin(bytes, "hand.glb", model_, map);
  }
  // The problems of a load that must fail, as text.
  std::string Failure(const Result<Skin>& r) {
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.value.has_value());
    return r.problems.ToString();
  }
  HandModel model_;
};

bool Near(Vec3 a, Vec3 b, float eps = 1e-5f) {
  return std::fabs(a.x - b.x) < eps && std::fabs(a.y - b.y) < eps && std::fabs(a.z - b.z) < eps;
}

void ExpectTwoJointSkin(const HandModel& model, const Result<Skin>& r) {
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  const Skin& skin = *r.value;
  ASSERT_EQ(skin.joint_count(), 2);
  EXPECT_EQ(skin.joints[0].name, "palm");
  EXPECT_EQ(skin.joints[0].node, model.FindNode("palm"));
  EXPECT_EQ(skin.joints[0].parent, -1);
  EXPECT_EQ(skin.joints[1].name, "index_1");
  EXPECT_EQ(skin.joints[1].node, model.FindNode("index_1"));
  EXPECT_EQ(skin.joints[1].parent, 0);
  EXPECT_TRUE(Near(skin.joints[0].bind.t, {0, 0.24f, 0}));
  EXPECT_TRUE(Near(skin.joints[1].bind.t, {kIndexX, kIndexY, 0}));
  EXPECT_TRUE(Near(skin.joints[1].bind.x, {1, 0, 0}));
  ASSERT_EQ(skin.vertex_count(), 6);
  EXPECT_EQ(skin.mesh.triangle_count(), 4);
  for (int v = 0; v < 6; ++v) {
    const float w1 = v < 2 ? 0 : v < 4 ? 0.5f : 1;
    float w[2] = {0, 0};
    for (int k = 0; k < kMaxSkinInfluences; ++k) {
      if (skin.weights[v][k] > 0) w[skin.joint_indices[v][k]] += skin.weights[v][k];
    }
    EXPECT_NEAR(w[1], w1, 1e-4) << "vertex " << v;
    EXPECT_NEAR(w[0] + w[1], 1, 1e-6) << "vertex " << v;
    EXPECT_TRUE(Near(skin.mesh.normals[v], {0, 0, 1}));
  }
  std::string why;
  EXPECT_TRUE(ValidateSkin(skin, model, &why)) << why;
}

// [SECTION] Reading

TEST_F(GltfSkinTest, ReadsJointsWeightsAndBindOfAHandWrittenGlb) {
  ExpectTwoJointSkin(model_, Parse(MakeTwoJointGlb().bytes()));
}

TEST_F(GltfSkinTest, ReadsShortJointsNormalisedWeightsAndByteIndices) {
  ExpectTwoJointSkin(model_, Parse(MakeTwoJointGlb(/*short_types=*/true).bytes()));
}

TEST_F(GltfSkinTest, ReadsGltfWithExternalAndDataUriBuffers) {
  const TwoJointGlb g = MakeTwoJointGlb();
  TempDir dir;
  json doc = g.doc;
  doc["buffers"][0]["uri"] = "hand data.bin";
  testing::WriteAll(dir.File("hand data.bin"), g.bin);
  testing::WriteAll(dir.File("hand.gltf"), doc.dump(2));
  ExpectTwoJointSkin(model_, LoadGltfSkin(dir.File("hand.gltf"), model_, nullptr));

  static const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string uri = "data:application/octet-stream;base64,";
  for (size_t i = 0; i < g.bin.size(); i += 3) {
    uint32_t n = uint8_t(g.bin[i]) << 16;
    if (i + 1 < g.bin.size()) n |= uint8_t(g.bin[i + 1]) << 8;
    if (i + 2 < g.bin.size()) n |= uint8_t(g.bin[i + 2]);
    uri += kBase64[(n >> 18) & 63];
    uri += kBase64[(n >> 12) & 63];
    uri += i + 1 < g.bin.size() ? kBase64[(n >> 6) & 63] : '=';
    uri += i + 2 < g.bin.size() ? kBase64[n & 63] : '=';
  }
  doc["buffers"][0]["uri"] = uri;
  ExpectTwoJointSkin(model_, Parse(doc.dump()));
}

TEST_F(GltfSkinTest, KeepsTheFourLargestWeightsRenormalised) {
  TwoJointGlb g = MakeTwoJointGlb();
  // Six joints, all at the palm; vertex weights 0.3 0.25 0.2 0.1 | 0.1 0.05.
  json& nodes = g.doc["nodes"];
  for (int i = 0; i < 4; ++i) nodes.push_back({{"name", "extra" + std::to_string(i)}});
  g.doc["skins"][0]["joints"] = {0, 1, 3, 4, 5, 6};
  g.doc["skins"][0].erase("inverseBindMatrices");
  std::string& bin = g.bin;
  const size_t at = bin.size();
  for (int v = 0; v < 6; ++v) {
    const uint8_t j[8] = {5, 1, 2, 3, 4, 0, 0, 0};
    Put(&bin, j, 8);
  }
  const size_t wat = bin.size();
  for (int v = 0; v < 6; ++v) {
    const float w[8] = {0.3f, 0.25f, 0.2f, 0.1f, 0.1f, 0.05f, 0, 0};
    Put(&bin, w, sizeof w);
  }
  json& views = g.doc["bufferViews"];
  views.push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", 48}, {"byteStride", 8}});
  views.push_back({{"buffer", 0}, {"byteOffset", wat}, {"byteLength", 192}, {"byteStride", 32}});
  json& acc = g.doc["accessors"];
  const size_t jv = views.size() - 2;
  acc.push_back({{"bufferView", jv}, {"componentType", 5121}, {"count", 6}, {"type", "VEC4"}});
  acc.push_back({{"bufferView", jv},
                 {"byteOffset", 4},
                 {"componentType", 5121},
                 {"count", 6},
                 {"type", "VEC4"}});
  acc.push_back({{"bufferView", jv + 1}, {"componentType", 5126}, {"count", 6}, {"type", "VEC4"}});
  acc.push_back({{"bufferView", jv + 1},
                 {"byteOffset", 16},
                 {"componentType", 5126},
                 {"count", 6},
                 {"type", "VEC4"}});
  json& attributes = g.doc["meshes"][0]["primitives"][0]["attributes"];
  const size_t a0 = acc.size() - 4;
  attributes["JOINTS_0"] = a0;
  attributes["JOINTS_1"] = a0 + 1;
  attributes["WEIGHTS_0"] = a0 + 2;
  attributes["WEIGHTS_1"] = a0 + 3;
  g.doc["buffers"][0]["byteLength"] = bin.size();
  const Result<Skin> r = Parse(g.bytes());
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  // Without inverse bind matrices: a warning, the joints' node placements.
  EXPECT_EQ(r.problems.WarningCount(), 1);
  EXPECT_TRUE(Near(r.value->joints[1].bind.t, {kIndexX, kIndexY, 0}));
  const float kept = 0.3f + 0.25f + 0.2f + 0.1f;
  for (int v = 0; v < 6; ++v) {
    const auto& w = r.value->weights[v];
    EXPECT_NEAR(w[0], 0.3f / kept, 1e-6);
    EXPECT_NEAR(w[1], 0.25f / kept, 1e-6);
    EXPECT_NEAR(w[2], 0.2f / kept, 1e-6);
    EXPECT_NEAR(w[3], 0.1f / kept, 1e-6);
    for (uint8_t j : r.value->joint_indices[v]) {
      EXPECT_NE(r.value->joints[j].name, "palm");  // Its weight, 0.05, is the smallest.
    }
  }
}

// [SECTION] Bad files: clear messages, no crash

TEST_F(GltfSkinTest, AMissingFileOrAFolderIsAnError) {
  TempDir dir;
  const Result<Skin> missing = LoadGltfSkin(dir.File("none.glb"), model_, nullptr);
  EXPECT_NE(Failure(missing).find(dir.File("none.glb") + ": error: cannot open"), std::string::npos)
      << missing.problems.ToString();
  EXPECT_NE(Failure(LoadGltfSkin(dir.path(), model_, nullptr)).find(dir.path()), std::string::npos);
}

TEST_F(GltfSkinTest, SomethingElseIsNotGltf) {
  EXPECT_NE(Failure(Parse("P3\n2 2\n")).find("hand.glb: error: not a glTF file"),
            std::string::npos);
  EXPECT_NE(Failure(Parse("")).find("not a glTF file"), std::string::npos);
  EXPECT_NE(Failure(Parse("{\"asset\": {}}")).find("no asset.version"), std::string::npos);
  EXPECT_NE(Failure(Parse("{\n\"asset\": [1,\n}")).find("hand.glb:3: error: not valid JSON"),
            std::string::npos);
}

TEST_F(GltfSkinTest, AGltfWithoutASkinIsAnError) {
  TwoJointGlb g = MakeTwoJointGlb();
  g.doc["nodes"][2].erase("skin");
  EXPECT_NE(Failure(Parse(g.bytes()))
                .find("hand.glb: error: the glTF has no skinned mesh: a hand needs a skin "
                      "(joints and weights)"),
            std::string::npos);
}

TEST_F(GltfSkinTest, ATruncatedGlbIsAnError) {
  const std::string bytes = MakeTwoJointGlb().bytes();
  for (size_t keep : {size_t(3), size_t(12), size_t(30), bytes.size() / 2, bytes.size() - 1}) {
    const std::string text = Failure(Parse(bytes.substr(0, keep)));
    EXPECT_TRUE(text.find("truncated") != std::string::npos ||
                text.find("not a glTF file") != std::string::npos)
        << keep << ": " << text;
  }
  // A header that says less than the chunks need.
  std::string shortened = bytes;
  const uint32_t length = uint32_t(bytes.size() - 40);
  std::memcpy(&shortened[8], &length, 4);
  EXPECT_NE(Failure(Parse(shortened)).find("truncated"), std::string::npos);
}

TEST_F(GltfSkinTest, BadAccessorsAndIndicesAreErrors) {
  auto failure_with = [&](auto edit) {
    TwoJointGlb g = MakeTwoJointGlb();
    edit(g);
    return Failure(Parse(g.bytes()));
  };
  EXPECT_NE(failure_with([](TwoJointGlb& g) { g.doc["accessors"][0]["count"] = 7; })
                .find("accessor 0 (POSITION of mesh 'strip' primitive 0) needs 84 bytes of "
                      "bufferView 0, which has 72"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["bufferViews"][1]["byteLength"] = 100000;
            }).find("runs past the end of buffer 0"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["accessors"][0]["componentType"] = 7;
            }).find("unknown componentType 7"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["accessors"][3]["componentType"] = 5121;
            }).find("componentType 5121 is not allowed here"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["accessors"][0]["type"] = "VEC2";
            }).find("must be of type VEC3"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 42;
            }).find("names accessors[42], which does not exist"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["accessors"][1]["count"] = 5;
            }).find("NORMAL has 5 elements, POSITION 6"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["accessors"][4]["count"] = 11;
            }).find("11 indices, not a multiple of 3"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              const uint16_t bad = 99;
              std::memcpy(&g.bin[g.doc["bufferViews"][4]["byteOffset"].get<size_t>()], &bad, 2);
            }).find("index 99 names vertex 99 of 6"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.bin[g.doc["bufferViews"][2]["byteOffset"].get<size_t>()] = 9;
            }).find("vertex 0 is bound to joint 9 of a skin with 2"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
            }).find("has no JOINTS_0 and WEIGHTS_0"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["meshes"][0]["primitives"][0]["mode"] = 1;
            }).find("mode 1 is not TRIANGLES"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["accessors"][5]["count"] = 1;
            }).find("2 joints but 1 inverse bind matrices"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["buffers"][0]["byteLength"] = 1 << 20;
            }).find("fewer than its byteLength"),
            std::string::npos);
  EXPECT_NE(failure_with([](TwoJointGlb& g) {
              g.doc["nodes"][1]["children"] = {0};
            }).find("the node hierarchy has a cycle"),
            std::string::npos);
}

TEST_F(GltfSkinTest, MoreThanTheMostJointsIsAnError) {
  TwoJointGlb g = MakeTwoJointGlb();
  json joints = json::array();
  for (int i = 0; i <= kMaxSkinJoints; ++i) {
    g.doc["nodes"].push_back({{"name", "j" + std::to_string(i)}});
    joints.push_back(3 + i);
  }
  g.doc["skins"][0]["joints"] = joints;
  EXPECT_NE(Failure(Parse(g.bytes())).find("the skin has 65 joints; at most 64 are allowed"),
            std::string::npos);
}

TEST_F(GltfSkinTest, RandomByteFlipsNeverCrash) {
  const std::string good = MakeTwoJointGlb().bytes();
  std::mt19937 rng(12345);
  int loaded = 0;
  for (int iteration = 0; iteration < 400; ++iteration) {
    std::string bytes = good;
    const int flips = 1 + int(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      // Half the flips in the binary chunk, half anywhere.
      const size_t at = f % 2 ? bytes.size() - 1 - rng() % 300 : rng() % bytes.size();
      bytes[at] = char(uint8_t(bytes[at]) ^ uint8_t(1 + rng() % 255));
    }
    const Result<Skin> r = Parse(bytes);
    if (r.ok()) {
      ++loaded;
      std::string why;
      EXPECT_TRUE(ValidateSkin(*r.value, model_, &why)) << why;
    } else {
      EXPECT_FALSE(r.problems.empty());
    }
  }
  EXPECT_GT(loaded, 0);  // Some flips land where they change nothing checked.
}

// [SECTION] Mapping files

std::string MapText(const std::string& joints_body,
                    const std::string& placement =
                        R"({"rotate_deg": [0, 0, 0], "translate": [0, 0, 0], "scale": 1})") {
  return "{\n  \"format\": \"dactyl-hand-map\",\n  \"version\": 1,\n  \"placement\": " + placement +
         ",\n  \"joints\": {\n" + joints_body + "\n  }\n}\n";
}

TEST(HandMapTest, ReadsPlacementAndJoints) {
  const Result<HandMap> r =
      ParseHandMap(MapText(R"(    "a": {"node": "palm", "correction_deg": [0, 0, 90]},
    "b": {"parent": "a"})",
                           R"({"rotate_deg": [90, 0, 0], "translate": [0, 0.24, 0], "scale": 2})"),
                   "m.json");
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  const HandMap& map = *r.value;
  EXPECT_EQ(map.path, "m.json");
  EXPECT_FLOAT_EQ(map.scale, 2);
  EXPECT_TRUE(Near(map.placement.Apply({0, 1, 0}), {0, 0.24f, 1}));  // X by 90: y -> z.
  ASSERT_EQ(map.joints.size(), 2u);
  EXPECT_EQ(map.joints.at("a").node, "palm");
  EXPECT_EQ(map.joints.at("a").line, 6);
  EXPECT_TRUE(Near(map.joints.at("a").correction.Rotate({1, 0, 0}), {0, 1, 0}));
  EXPECT_EQ(map.joints.at("b").parent, "a");
  EXPECT_EQ(map.joints.at("b").node, "");
}

TEST(HandMapTest, ErrorsCarryTheLine) {
  auto text_of = [](const std::string& json) {
    const Result<HandMap> r = ParseHandMap(json, "m.json");
    EXPECT_FALSE(r.ok());
    return r.problems.ToString();
  };
  EXPECT_NE(text_of(MapText(R"(    "a": {"node": 3})"))
                .find("m.json:6: error: joint 'a': 'node' "
                      "must be the name"),
            std::string::npos);
  EXPECT_NE(text_of(MapText("    \"a\": {\"node\": \"palm\"},\n    \"b\": {\"node\": "
                            "\"index_1\", \"correction_deg\": [1, 2]}"))
                .find("m.json:7: error: joint 'b': 'correction_deg' must be [x, y, z]"),
            std::string::npos);
  EXPECT_NE(text_of(MapText("    \"a\": {\"parent\": \"b\"},\n    \"b\": {\"parent\": \"c\"},\n"
                            "    \"c\": {\"parent\": \"a\"}"))
                .find("m.json:6: error: joint 'a': parent cycle: a -> b -> c -> a"),
            std::string::npos);
  // Found by the hand_map fuzzer: an empty name was taken as a joint.
  EXPECT_NE(
      text_of(MapText(R"(    "": {"node": "palm"})")).find("a joint's name must not be empty"),
      std::string::npos);
  EXPECT_NE(text_of(MapText(R"(    "a": {"parent": "a"})"))
                .find("m.json:6: error: joint 'a': "
                      "parent cycle: a -> a"),
            std::string::npos);
  EXPECT_NE(text_of(MapText("    \"a\": {\"node\": \"palm\"},\n    \"a\": {\"node\": \"palm\"}"))
                .find("m.json:7: error: joint 'a' is listed twice"),
            std::string::npos);
  EXPECT_NE(text_of(MapText(R"(    "a": {"node": "palm"})", R"({"scale": -1})"))
                .find("m.json:4: error: placement: 'scale' must be a number above 0"),
            std::string::npos);
  EXPECT_NE(text_of(MapText(R"(    "a": {"node": "palm"})", R"({"mirror": "left"})"))
                .find("m.json:4: error: placement: 'mirror' must be true (a left hand) or false"),
            std::string::npos);
  EXPECT_NE(text_of(MapText(R"(    "a": {"node": "palm"})", R"({"translate": "up"})"))
                .find("m.json:4: error: placement: 'translate' must be [x, y, z] in metres"),
            std::string::npos);
  EXPECT_NE(text_of("{\n  \"format\": \"dactyl-hand-map\",\n  \"version\": 1,\n  \"joints\": "
                    "{\"a\": {}}\n}")
                .find("m.json:1: error: missing 'placement'"),
            std::string::npos);
  EXPECT_NE(text_of("{\n  \"format\": \"dactyl-hand-map\",\n  \"version\": 1,\n  \"placement\": "
                    "{},\n  \"joints\": []\n}")
                .find("m.json:5: error: 'joints' must be a non-empty object"),
            std::string::npos);
  EXPECT_NE(text_of("{\n  \"format\": \"dactyl-hand-model\"\n}").find("m.json:2: error: 'format'"),
            std::string::npos);
  EXPECT_NE(text_of("{\n  \"format\": \"dactyl-hand-map\",\n  \"version\": 1,,\n}")
                .find("m.json:3: error: not valid JSON"),
            std::string::npos);
}

TEST_F(GltfSkinTest, MapNamesAreCheckedAgainstTheModelAndTheGltf) {
  const std::string glb = MakeTwoJointGlb().bytes();
  auto text_of = [&](const std::string& joints) {
    const Result<HandMap> map = ParseHandMap(MapText(joints), "m.json");
    EXPECT_TRUE(map.ok()) << map.problems.ToString();
    return Failure(Parse(glb, &*map.value));
  };
  EXPECT_NE(text_of("    \"palm\": {\"node\": \"palm\"},\n    \"index_1\": {\"node\": \"index_9\"}")
                .find("m.json:7: error: joint 'index_1': unknown node 'index_9' (the hand "
                      "model's nodes: forearm, palm, thumb_1"),
            std::string::npos);
  EXPECT_NE(text_of("    \"palm\": {\"node\": \"palm\"},\n    \"wrist\": {\"node\": \"palm\"}")
                .find("m.json:7: error: unknown joint 'wrist': hand.glb has no joint of that "
                      "name"),
            std::string::npos);
  EXPECT_NE(text_of(R"(    "index_1": {"node": "index_1", "parent": "elbow"})")
                .find("m.json:6: error: unknown joint 'elbow'"),
            std::string::npos);
  // A cycle through the glTF's own tree (index_1 is palm's child there).
  EXPECT_NE(text_of(R"(    "palm": {"node": "palm", "parent": "index_1"})")
                .find("m.json:6: error: the joints' parents form a cycle"),
            std::string::npos);
}

TEST_F(GltfSkinTest, AMapPlacesTheSkinAndGivesTheTree) {
  // The two joints as siblings in the glTF; the map makes index_1 palm's
  // child, moves everything by +1 in z, doubles it and turns it 90 degrees
  // about z (x -> y).
  TwoJointGlb g = MakeTwoJointGlb();
  g.doc["nodes"][0].erase("children");
  const Result<HandMap> map =
      ParseHandMap(MapText(R"(    "palm": {"node": "palm"},
    "index_1": {"node": "index_1", "parent": "palm", "correction_deg": [0, 0, 10]})",
                           R"({"rotate_deg": [0, 0, 90], "translate": [0, 0, 1], "scale": 2})"),
                   "m.json");
  ASSERT_TRUE(map.ok()) << map.problems.ToString();
  const Result<Skin> r = Parse(g.bytes(), &*map.value);
  ASSERT_TRUE(r.ok()) << r.problems.ToString();
  const Skin& skin = *r.value;
  ASSERT_EQ(skin.joint_count(), 2);
  EXPECT_EQ(skin.joints[1].parent, 0);
  EXPECT_TRUE(Near(skin.joints[1].bind.t, {-2 * kIndexY, 2 * kIndexX, 1}));
  EXPECT_TRUE(Near(skin.joints[1].bind.x, {0, 1, 0}));
  EXPECT_TRUE(Near(skin.mesh.positions[0], {-0.5f, -0.02f, 1}));
  EXPECT_TRUE(Near(skin.mesh.normals[0], {0, 0, 1}));
  EXPECT_TRUE(Near(skin.joints[1].correction.Rotate({1, 0, 0}),
                   {std::cos(0.174533f), std::sin(0.174533f), 0}));
}

TEST_F(GltfSkinTest, AMirroredMapMakesALeftRigARightHand) {
  // The same two joints worn as a left hand: x -> -x before the placement
  // (none here), triangles wound the other way, joints' frames still
  // rotations.
  const Result<HandMap> plain = ParseHandMap(
      MapText("    \"palm\": {\"node\": \"palm\"},\n    \"index_1\": {\"node\": \"index_1\"}"),
      "m.json");
  const Result<HandMap> mirrored = ParseHandMap(
      MapText("    \"palm\": {\"node\": \"palm\"},\n    \"index_1\": {\"node\": \"index_1\"}",
              R"({"mirror": true})"),
      "m.json");
  ASSERT_TRUE(plain.ok() && mirrored.ok()) << mirrored.problems.ToString();
  EXPECT_FALSE(plain.value->mirror);
  EXPECT_TRUE(mirrored.value->mirror);
  const std::string glb = MakeTwoJointGlb().bytes();
  const Result<Skin> a = Parse(glb, &*plain.value), b = Parse(glb, &*mirrored.value);
  ASSERT_TRUE(a.ok() && b.ok()) << b.problems.ToString();
  ASSERT_EQ(a.value->vertex_count(), b.value->vertex_count());
  for (int v = 0; v < a.value->vertex_count(); ++v) {
    const Vec3 p = a.value->mesh.positions[v], n = a.value->mesh.normals[v];
    EXPECT_TRUE(Near(b.value->mesh.positions[v], {-p.x, p.y, p.z})) << v;
    EXPECT_TRUE(Near(b.value->mesh.normals[v], {-n.x, n.y, n.z})) << v;
  }
  const std::vector<uint32_t>& ia = a.value->mesh.indices;
  const std::vector<uint32_t>& ib = b.value->mesh.indices;
  ASSERT_EQ(ia.size(), ib.size());
  for (size_t i = 0; i + 2 < ia.size(); i += 3) {
    EXPECT_EQ(ib[i], ia[i]);
    EXPECT_EQ(ib[i + 1], ia[i + 2]);
    EXPECT_EQ(ib[i + 2], ia[i + 1]);
  }
  const Transform& j = b.value->joints[1].bind;
  EXPECT_TRUE(Near(j.t, {-a.value->joints[1].bind.t.x, a.value->joints[1].bind.t.y,
                         a.value->joints[1].bind.t.z}));
  EXPECT_GT(Dot(Cross(j.x, j.y), j.z), 0.99f);  // A rotation, not a reflection.
}

// [SECTION] The WebXR generic hand

// SHA-256 (FIPS 180-4), for checking the npm package's file.
std::string Sha256Hex(const std::string& data) {
  static const uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
      0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
      0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
      0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
      0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
      0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
      0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
      0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
      0xc67178f2};
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string m = data;
  const uint64_t bits = uint64_t(data.size()) * 8;
  m += char(0x80);
  while (m.size() % 64 != 56) m += char(0);
  for (int i = 7; i >= 0; --i) m += char((bits >> (i * 8)) & 0xff);
  auto rotr = [](uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (size_t chunk = 0; chunk < m.size(); chunk += 64) {
    uint32_t w[64];
    for (int i = 0; i < 16; ++i) {
      w[i] = uint32_t(uint8_t(m[chunk + 4 * i])) << 24 |
             uint32_t(uint8_t(m[chunk + 4 * i + 1])) << 16 |
             uint32_t(uint8_t(m[chunk + 4 * i + 2])) << 8 | uint32_t(uint8_t(m[chunk + 4 * i + 3]));
    }
    for (int i = 16; i < 64; ++i) {
      const uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a[8];
    std::memcpy(a, h, sizeof a);
    for (int i = 0; i < 64; ++i) {
      const uint32_t s1 = rotr(a[4], 6) ^ rotr(a[4], 11) ^ rotr(a[4], 25);
      const uint32_t ch = (a[4] & a[5]) ^ (~a[4] & a[6]);
      const uint32_t t1 = a[7] + s1 + ch + k[i] + w[i];
      const uint32_t s0 = rotr(a[0], 2) ^ rotr(a[0], 13) ^ rotr(a[0], 22);
      const uint32_t maj = (a[0] & a[1]) ^ (a[0] & a[2]) ^ (a[1] & a[2]);
      std::memmove(a + 1, a, 7 * sizeof(uint32_t));
      a[4] += t1;
      a[0] = t1 + s0 + maj;
    }
    for (int i = 0; i < 8; ++i) h[i] += a[i];
  }
  static const char kHex[] = "0123456789abcdef";
  std::string hex;
  for (uint32_t v : h) {
    for (int i = 28; i >= 0; i -= 4) hex += kHex[(v >> i) & 15];
  }
  return hex;
}

TEST(Sha256Test, KnownDigests) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

// The WebXR generic hands of @webxr-input-profiles/assets 1.0.20 and
// their mapping files.
struct WebXrHand {
  const char* glb;
  const char* sha256;
  const char* map;
};
const WebXrHand kWebXrRight{
    "tests/js/node_modules/@webxr-input-profiles/assets/dist/profiles/generic-hand/right.glb",
    "291790c14f7f88a7f9bd35330c47392ed8e8d395ae6728f4bb7089f1bc1f2b96",
    "assets/hand/webxr-generic-hand.map.json"};
const WebXrHand kWebXrLeft{
    "tests/js/node_modules/@webxr-input-profiles/assets/dist/profiles/generic-hand/left.glb",
    "bc67783144944ea1cda54d9247885825ea5fb9d4651469fe7d00be517a5c2b87",
    "assets/hand/webxr-generic-left-hand.map.json"};
void PrintTo(const WebXrHand& hand, std::ostream* os) { *os << hand.glb; }

// Reads a WebXR hand and wears it with its map, failing (not skipping)
// when the npm package is missing or is another version.
void LoadWebXr(const WebXrHand& hand, const HandModel& model, std::string* bytes, Skin* out) {
  const std::string path = testing::SourcePath(hand.glb);
  *bytes = testing::ReadAll(path);
  ASSERT_FALSE(bytes->empty()) << path
                               << " is missing: run `npm ci` in tests/js (scripts/setup.sh "
                                  "test does)";
  ASSERT_EQ(Sha256Hex(*bytes), hand.sha256)
      << path << " is not the file of @webxr-input-profiles/assets 1.0.20";
  const Result<HandMap> map = LoadHandMap(testing::SourcePath(hand.map));
  ASSERT_TRUE(map.ok()) << map.problems.ToString();
  ASSERT_TRUE(map.problems.empty()) << map.problems.ToString();
  Result<Skin> skin = ParseGltfSkin(*bytes, path, model, &*map.value);
  ASSERT_TRUE(skin.ok()) << skin.problems.ToString();
  ASSERT_TRUE(skin.problems.empty()) << skin.problems.ToString();
  *out = std::move(*skin.value);
}

int JointNamed(const Skin& skin, const std::string& name) {
  for (int j = 0; j < skin.joint_count(); ++j) {
    if (skin.joints[j].name == name) return j;
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

// The right hand, and the left worn as its mirror image: every test holds
// for both.
class WebXrHandTest : public ::testing::TestWithParam<WebXrHand> {
 protected:
  void SetUp() override {
    model_ = testing::LoadBundledHand();
    ASSERT_NO_FATAL_FAILURE(LoadWebXr(GetParam(), model_, &bytes_, &skin_));
    rest_.resize(model_.node_count());
    ASSERT_TRUE(ComputeForwardKinematics(model_, Phase{}, rest_.data(), model_.node_count()));
  }
  int Joint(const std::string& name) const { return JointNamed(skin_, name); }
  // The skin's vertices at `phase`.
  std::vector<Vec3> Posed(const Phase& phase, std::vector<Vec3>* normals = nullptr) const {
    std::vector<Transform> pose(model_.node_count());
    ComputeForwardKinematics(model_, phase, pose.data(), model_.node_count());
    std::vector<Vec3> positions;
    SkinVerticesAt(skin_, rest_.data(), pose.data(), &positions, normals);
    return positions;
  }
  // The mean of the vertices bound mostly to `joint`.
  Vec3 MeanOf(const std::vector<Vec3>& positions, int joint) const {
    Vec3 sum;
    int n = 0;
    for (int v = 0; v < skin_.vertex_count(); ++v) {
      if (skin_.joint_indices[v][0] == joint && skin_.weights[v][0] > 0.5f) {
        sum = sum + positions[v];
        ++n;
      }
    }
    EXPECT_GT(n, 0) << skin_.joints[joint].name;
    return n ? sum * (1.f / n) : sum;
  }
  HandModel model_;
  std::string bytes_;
  Skin skin_;
  std::vector<Transform> rest_;
};

TEST_P(WebXrHandTest, LoadsWithItsMap) {
  EXPECT_EQ(skin_.joint_count(), 25);
  EXPECT_GT(skin_.vertex_count(), 1000);
  for (int v = 0; v < skin_.vertex_count(); ++v) {
    float sum = 0;
    for (float w : skin_.weights[v]) sum += w;
    ASSERT_NEAR(sum, 1, 1e-5) << "vertex " << v;
  }
  EXPECT_EQ(skin_.joints[Joint("wrist")].node, model_.FindNode("palm"));
  EXPECT_EQ(skin_.joints[Joint("index-finger-phalanx-intermediate")].node,
            model_.FindNode("index_2"));
  EXPECT_EQ(skin_.joints[Joint("index-finger-metacarpal")].node, -1);
  EXPECT_EQ(skin_.joints[Joint("index-finger-tip")].parent, Joint("index-finger-phalanx-distal"));
  // The wrist sits on our palm node's origin.
  EXPECT_TRUE(Near(skin_.joints[Joint("wrist")].bind.t, rest_[model_.FindNode("palm")].t, 1e-3f));
}

TEST_P(WebXrHandTest, RestPoseIsOurs) {
  std::vector<Vec3> normals;
  const std::vector<Vec3> p = Posed(Phase{}, &normals);
  const Vec3 wrist = MeanOf(p, Joint("wrist"));
  const Vec3 index_tip = MeanOf(p, Joint("index-finger-phalanx-distal"));
  const Vec3 middle_tip = MeanOf(p, Joint("middle-finger-phalanx-distal"));
  const Vec3 pinky_tip = MeanOf(p, Joint("pinky-finger-phalanx-distal"));
  const Vec3 thumb_tip = MeanOf(p, Joint("thumb-phalanx-distal"));
  // Fingers up, straight: the index tip well above the palm, near its MCP's x.
  EXPECT_GT(index_tip.y - wrist.y, 0.12f);
  EXPECT_GT(middle_tip.y, index_tip.y);
  EXPECT_LT(std::fabs(index_tip.z - wrist.z), 0.02f);
  // A right hand seen from the palm: thumb at +x, pinky at -x.
  EXPECT_GT(index_tip.x, pinky_tip.x + 0.04f);
  EXPECT_GT(thumb_tip.x, index_tip.x);
  // The palm faces +z: the mean normal of the palm's front vertices (the
  // wrist's, in front of the joints' plane).
  Vec3 n_sum;
  for (int v = 0; v < skin_.vertex_count(); ++v) {
    if (skin_.joint_indices[v][0] == Joint("wrist") && skin_.weights[v][0] > 0.5f &&
        p[v].z > wrist.z && p[v].y > wrist.y + 0.02f) {
      n_sum = n_sum + normals[v];
    }
  }
  const float len = std::sqrt(Dot(n_sum, n_sum));
  ASSERT_GT(len, 0);
  EXPECT_GT(n_sum.z / len, 0.5f);
}

TEST_P(WebXrHandTest, IndexFlexionMovesItsTipTowardThePalmSide) {
  const std::vector<Vec3> rest = Posed(Phase{});
  Phase flexed{};
  flexed[Dof::kIndex1x] = 90;
  const std::vector<Vec3> bent = Posed(flexed);
  const int tip = Joint("index-finger-phalanx-distal");
  const Vec3 before = MeanOf(rest, tip), after = MeanOf(bent, tip);
  EXPECT_GT(after.z - before.z, 0.04f);
  EXPECT_LT(after.y, before.y - 0.03f);
  // The middle finger stays.
  const int middle = Joint("middle-finger-phalanx-distal");
  EXPECT_TRUE(Near(MeanOf(rest, middle), MeanOf(bent, middle), 1e-4f));
}

TEST_P(WebXrHandTest, RandomByteFlipsNeverCrash) {
  std::mt19937 rng(7);
  for (int iteration = 0; iteration < 200; ++iteration) {
    std::string bytes = bytes_;
    for (int f = 0; f < 3; ++f) {
      // Mostly in the JSON chunk (its first ~6 kB), where structure lives.
      const size_t at = f == 0 ? rng() % bytes.size() : 12 + rng() % 6000;
      bytes[at] = char(uint8_t(bytes[at]) ^ uint8_t(1 + rng() % 255));
    }
    const Result<Skin> r = ParseGltfSkin(bytes, GetParam().glb, model_, nullptr);
    if (r.ok()) {
      std::string why;
      EXPECT_TRUE(ValidateSkin(*r.value, model_, &why)) << why;
    }
  }
}

TEST_P(WebXrHandTest, TrianglesFaceTheWayTheirNormalsDo) {
  // Wound against its normals (a mirror without rewinding), the hand
  // would be drawn inside out: culled from the front, lit from behind.
  const Mesh& m = skin_.mesh;
  int agree = 0, triangles = 0;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const Vec3 a = m.positions[m.indices[i]], b = m.positions[m.indices[i + 1]],
               c = m.positions[m.indices[i + 2]];
    const Vec3 n =
        m.normals[m.indices[i]] + m.normals[m.indices[i + 1]] + m.normals[m.indices[i + 2]];
    agree += Dot(Cross(b - a, c - a), n) > 0;
    ++triangles;
  }
  EXPECT_GT(agree, triangles * 99 / 100) << agree << " of " << triangles;
}

INSTANTIATE_TEST_SUITE_P(RightAndLeft, WebXrHandTest, ::testing::Values(kWebXrRight, kWebXrLeft),
                         [](const ::testing::TestParamInfo<WebXrHand>& info) {
                           return info.index == 0 ? "right" : "left";
                         });

TEST(WebXrLeftHandTest, MirroredItStandsAsTheRightHandDoes) {
  // The left map's corrections give each mirrored joint that follows a node
  // the rest frame the right map gives the right hand's (the WebXR hands
  // are mirror images but for a few millimetres), so --left with the left
  // hand spells as the right. The joints that follow no node (metacarpals,
  // tips) keep the rig's own frames: up to 5 degrees and 8 mm apart.
  const HandModel model = testing::LoadBundledHand();
  std::string bytes;
  Skin right, left;
  ASSERT_NO_FATAL_FAILURE(LoadWebXr(kWebXrRight, model, &bytes, &right));
  ASSERT_NO_FATAL_FAILURE(LoadWebXr(kWebXrLeft, model, &bytes, &left));
  ASSERT_EQ(left.joint_count(), right.joint_count());
  int followers = 0;
  for (const SkinJoint& r : right.joints) {
    const SkinJoint& l = left.joints[JointNamed(left, r.name)];
    EXPECT_EQ(l.node, r.node) << r.name;
    EXPECT_LT(Length(l.bind.t - r.bind.t), 0.008f) << r.name;
    if (r.node < 0) continue;
    ++followers;
    EXPECT_LT(Length(l.bind.t - r.bind.t), 0.004f) << r.name;
    const Transform rr = Transform{r.bind.x, r.bind.y, r.bind.z, {}} * r.correction;
    const Transform lr = Transform{l.bind.x, l.bind.y, l.bind.z, {}} * l.correction;
    // The angle between the two frames, from the trace of lr^T rr.
    const float trace = Dot(lr.x, rr.x) + Dot(lr.y, rr.y) + Dot(lr.z, rr.z);
    EXPECT_GT(trace, 1 + 2 * std::cos(0.0175f * 1.f)) << r.name << ": more than 1 degree apart";
  }
  EXPECT_EQ(followers, 16);
}

}  // namespace
}  // namespace dactyl
