// SPDX-License-Identifier: MIT
// BuildSkinnedAlphabetGltf: a letter's clip and its release clip for every
// letter, timed as the letter spelled alone.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "dactyl/export/gltf_alphabet_export.h"
#include "gltf_accessor.h"
#include "skinned_export_fixture.h"

namespace dactyl {
namespace {

using nlohmann::json;

class GltfAlphabetExportTest : public testing::SkinnedExportFixture {
 protected:
  GltfAsset Export(const Alphabet& alphabet, const SpellOptions& spell = {},
                   const GltfOptions& options = {}) {
    letters_ = SpellEachLetter(alphabet, spell);
    return BuildSkinnedAlphabetGltf(model_, skin_, alphabet, letters_, options);
  }
  // The clip's sample times (its sampler's input; every channel shares it).
  static std::vector<float> Times(const json& g, const GltfAsset& asset, int animation) {
    const int input = g["animations"][animation]["samplers"][0]["input"];
    std::vector<float> times;
    for (int i = 0; i < g["accessors"][input]["count"].get<int>(); ++i) {
      times.push_back(testing::AccessorFloat(g, asset, input, i, 0, 1));
    }
    return times;
  }
  void ExpectPlacedAs(const json& g, const GltfAsset& asset, int animation, int sample,
                      const Phase& pose, const std::string& what) const {
    const std::vector<Transform> exported =
        testing::JointPlacements(g, asset, skin_, animation, sample);
    const std::vector<Transform> reference = PosedJoints(pose);
    for (int j = 0; j < skin_.joint_count(); ++j) {
      const std::string joint = what + ", " + skin_.joints[j].name;
      EXPECT_NEAR(exported[j].t.x, reference[j].t.x, 1e-4f) << joint;
      EXPECT_NEAR(exported[j].t.y, reference[j].t.y, 1e-4f) << joint;
      EXPECT_NEAR(exported[j].t.z, reference[j].t.z, 1e-4f) << joint;
      EXPECT_NEAR(exported[j].y.x, reference[j].y.x, 1e-4f) << joint;
      EXPECT_NEAR(exported[j].y.y, reference[j].y.y, 1e-4f) << joint;
      EXPECT_NEAR(exported[j].y.z, reference[j].y.z, 1e-4f) << joint;
    }
  }

  std::vector<SpelledLetter> letters_;
};

TEST_F(GltfAlphabetExportTest, TwoClipsALetterNamedAsTheLetters) {
  const GltfAsset asset = Export(alphabet_);
  const json g = json::parse(asset.json);
  ASSERT_EQ(alphabet_.letters.size(), 26u);
  ASSERT_EQ(letters_.size(), 26u);
  ASSERT_EQ(g["animations"].size(), 52u);
  EXPECT_EQ(asset.animations, 52);
  EXPECT_EQ(g["skins"].size(), 1u);
  EXPECT_EQ(g["meshes"].size(), 1u);
  for (size_t i = 0; i < 26; ++i) {
    const std::string& name = alphabet_.letters[i].name;
    const json& letter = g["animations"][2 * i];
    const json& release = g["animations"][2 * i + 1];
    EXPECT_EQ(letter["name"], name);
    EXPECT_EQ(release["name"], name + " release");
    EXPECT_EQ(letter["extras"]["letter"], name);
    EXPECT_EQ(letter["extras"]["clip"], "letter");
    EXPECT_EQ(release["extras"]["clip"], "release");
    EXPECT_EQ(release["extras"]["hand"], "right");
  }
  EXPECT_EQ(g["animations"][0]["name"], "A");
  EXPECT_EQ(g["animations"][19]["name"], "J release");
  // Every clip drives the same joints, so a clip played alone sets the
  // whole hand, whatever was played before it; J's path moves the forearm.
  std::set<std::pair<int, std::string>> first;
  for (const json& ch : g["animations"][0]["channels"]) {
    first.insert({ch["target"]["node"].get<int>(), ch["target"]["path"].get<std::string>()});
  }
  EXPECT_TRUE(first.count({1, "translation"})) << "the forearm's translation (J, Z)";
  for (const json& anim : g["animations"]) {
    std::set<std::pair<int, std::string>> targets;
    for (const json& ch : anim["channels"]) {
      targets.insert({ch["target"]["node"].get<int>(), ch["target"]["path"].get<std::string>()});
    }
    EXPECT_EQ(targets, first) << anim["name"];
  }
}

TEST_F(GltfAlphabetExportTest, EachClipLastsTheLetterSpelledAlone) {
  SpellOptions spell;
  spell.speed = 2;
  GltfOptions options;
  options.fps = 30;
  const GltfAsset asset = Export(alphabet_, spell, options);
  const json g = json::parse(asset.json);
  int samples = 0;
  for (size_t i = 0; i < letters_.size(); ++i) {
    // The timing rule itself, not the export's timeline: the letter spelled
    // alone at speed 2.
    const Timeline alone = SpellLetters({letters_[i].letter_id}, alphabet_, spell).timeline;
    const TimelineLetter& l = alone.letters.at(0);
    const std::string name = alphabet_.letters[letters_[i].letter_id].name;
    const std::vector<float> letter = Times(g, asset, 2 * i);
    const std::vector<float> release = Times(g, asset, 2 * i + 1);
    EXPECT_EQ(letter.front(), 0) << name;
    EXPECT_NEAR(letter.back(), l.hold_end, 1e-6f) << name;
    EXPECT_EQ(release.front(), 0) << name;
    EXPECT_NEAR(release.back(), l.end - l.hold_end, 1e-6f) << name;
    EXPECT_NEAR(l.end, alone.Duration(), 1e-6f) << name;
    // Sampled at --fps: every 1/30 s and the end.
    EXPECT_EQ(letter.size(), static_cast<size_t>(std::ceil(l.hold_end * 30 - 1e-3f)) + 1) << name;
    EXPECT_NEAR(letter[1], 1 / 30.f, 1e-6f) << name;
    samples += static_cast<int>(letter.size() + release.size());
    const json& extras = g["animations"][2 * i]["extras"];
    EXPECT_NEAR(extras["hold_start"].get<float>(), l.hold_start, 1e-6f) << name;
    EXPECT_NEAR(extras["hold_end"].get<float>(), l.hold_end, 1e-6f) << name;
    EXPECT_NEAR(extras["end"].get<float>(), l.end, 1e-6f) << name;
    EXPECT_EQ(extras["clip_start"].get<float>(), 0) << name;
    EXPECT_NEAR(g["animations"][2 * i + 1]["extras"]["clip_start"].get<float>(), l.hold_end, 1e-6f)
        << name;
    // The hold is a word's last letter's: the hold time times the factor.
    EXPECT_NEAR(l.hold_end - l.hold_start,
                alphabet_.timing.hold * alphabet_.timing.word_end_hold_factor / 2, 1e-5f)
        << name;
  }
  EXPECT_EQ(asset.samples, samples);
  // Twice as fast as at speed 1.
  const std::vector<SpelledLetter> slow = SpellEachLetter(alphabet_);
  EXPECT_NEAR(slow[0].timeline.letters[0].hold_end, 2 * letters_[0].timeline.letters[0].hold_end,
              1e-5f);
}

TEST_F(GltfAlphabetExportTest, ClipsRunFromTheFirstPhaseToTheHoldAndOnToTheRelease) {
  const GltfAsset asset = Export(alphabet_);
  const json g = json::parse(asset.json);
  for (const char* name : {"A", "J", "Z"}) {
    const int id = alphabet_.FindLetter(name);
    ASSERT_GE(id, 0);
    const Gesture& gesture = alphabet_.letters[id].gesture;
    const int letter = 2 * id, release = 2 * id + 1;
    const int last = static_cast<int>(Times(g, asset, letter).size()) - 1;
    const int release_last = static_cast<int>(Times(g, asset, release).size()) - 1;
    const std::string what(name);
    ExpectPlacedAs(g, asset, letter, 0, gesture.phases.front(), what + " at its start");
    ExpectPlacedAs(g, asset, letter, last, gesture.Hold(), what + " at the hold's end");
    ExpectPlacedAs(g, asset, release, 0, gesture.Hold(), what + " release at its start");
    ExpectPlacedAs(g, asset, release, release_last, gesture.Release(), what + " released");
  }
  // J traces a path: its clip passes through more than the hold.
  const int j = alphabet_.FindLetter("J");
  ASSERT_GT(alphabet_.letters[j].gesture.HoldIndex(), 1);
  const std::vector<Transform> start = testing::JointPlacements(g, asset, skin_, 2 * j, 0);
  const std::vector<Transform> end = testing::JointPlacements(
      g, asset, skin_, 2 * j, static_cast<int>(Times(g, asset, 2 * j).size()) - 1);
  EXPECT_GT(std::fabs(start[0].t.x - end[0].t.x) + std::fabs(start[0].t.y - end[0].t.y) +
                std::fabs(start[0].t.z - end[0].t.z),
            0.005f)
      << "J's forearm moves";
}

TEST_F(GltfAlphabetExportTest, LettersBeyondAToZKeepTheirNames) {
  const Alphabet german = *LoadAlphabet(testing::SourcePath("alphabets/german")).value;
  const GltfAsset asset = Export(german);
  const json g = json::parse(asset.json);
  ASSERT_EQ(g["animations"].size(), 2 * german.letters.size());
  std::set<std::string> names;
  for (const json& anim : g["animations"]) names.insert(anim["name"].get<std::string>());
  for (const char* name : {"SCH", "SCH release", "\xC3\x84", "\xC3\x84 release", "\xC3\x9F"}) {
    EXPECT_TRUE(names.count(name)) << name;
  }
}

TEST_F(GltfAlphabetExportTest, LettersThatFailedToLoadAreLeftOut) {
  const Alphabet broken = *LoadAlphabet(testing::TestData("broken_alphabet")).value;
  ASSERT_EQ(broken.letters.size(), 3u);
  ASSERT_FALSE(broken.letters[broken.FindLetter("B")].loaded);
  const GltfAsset asset = Export(broken);
  const json g = json::parse(asset.json);
  ASSERT_EQ(letters_.size(), 2u);
  ASSERT_EQ(g["animations"].size(), 4u);
  EXPECT_EQ(g["animations"][0]["name"], "A");
  EXPECT_EQ(g["animations"][2]["name"], "L");
  EXPECT_EQ(g["animations"][3]["name"], "L release");
}

TEST_F(GltfAlphabetExportTest, ALeftHandSaysSoAndNoLetterIsARiggedHand) {
  GltfOptions options;
  options.left = true;
  const json left = json::parse(Export(alphabet_, {}, options).json);
  EXPECT_EQ(left["animations"][5]["extras"]["hand"], "left");
  const GltfAsset empty = BuildSkinnedAlphabetGltf(model_, skin_, alphabet_, {});
  const json g = json::parse(empty.json);
  EXPECT_FALSE(g.contains("animations"));
  EXPECT_EQ(empty.animations, 0);
  EXPECT_EQ(g["skins"].size(), 1u);
}

TEST_F(GltfAlphabetExportTest, ProgressCountsTheClipsAndCanStop) {
  GltfOptions options;
  std::vector<int64_t> done;
  options.progress = [&](int64_t d, int64_t total) {
    EXPECT_EQ(total, 52);
    done.push_back(d);
    return true;
  };
  Export(alphabet_, {}, options);
  ASSERT_EQ(done.size(), 52u);
  EXPECT_EQ(done.front(), 1);
  EXPECT_EQ(done.back(), 52);
  options.progress = [](int64_t d, int64_t) { return d < 3; };
  EXPECT_TRUE(Export(alphabet_, {}, options).json.empty());
}

}  // namespace
}  // namespace dactyl
