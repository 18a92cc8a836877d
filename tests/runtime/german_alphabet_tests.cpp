// SPDX-License-Identifier: MIT
// The bundled German (DGS) alphabet: A-Z plus Ä, Ö, Ü, ß and SCH, in files
// named after them; the speller's longest match and case folding on its
// letters; Ä/Ö/Ü/ß are A/O/U/S moving down, J turns, T is G's hand with
// the thumb on the index. The checks every bundled alphabet passes are in
// bundled_alphabets_tests.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/model/forward_kinematics.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl {
namespace {

const std::string kDir = testing::SourcePath("alphabets/german");

// The letter names a text is spelled with.
std::vector<std::string> Letters(const Alphabet& a, const std::string& text) {
  const SpellResult r = Spell(text, a);
  EXPECT_TRUE(r.skipped.empty()) << text;
  std::vector<std::string> out;
  for (const TimelineLetter& l : r.timeline.letters) out.push_back(a.letters[l.letter_id].name);
  return out;
}

TEST(GermanAlphabetTest, HasTheGermanLettersInFilesNamedAfterThem) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  ASSERT_EQ(a.letters.size(), 31u);
  for (const char* name : {"Ä", "Ö", "Ü", "ß", "SCH"}) {
    const int i = a.FindLetter(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_EQ(a.letters[i].file, std::string(name) + ".xml");
    EXPECT_TRUE(a.letters[i].loaded) << name;
  }
}

TEST(GermanAlphabetTest, SpellsLongestMatchFirstAndFoldsCase) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  using V = std::vector<std::string>;
  EXPECT_EQ(Letters(a, "Schule"), (V{"SCH", "U", "L", "E"}));
  EXPECT_EQ(Letters(a, "SCHULE"), (V{"SCH", "U", "L", "E"}));
  EXPECT_EQ(Letters(a, "Sch"), (V{"SCH"}));
  EXPECT_EQ(Letters(a, "SC"), (V{"S", "C"}));  // No SCH without its H.
  EXPECT_EQ(Letters(a, "Straße"), (V{"S", "T", "R", "A", "ß", "E"}));
  EXPECT_EQ(Letters(a, "ärger"), (V{"Ä", "R", "G", "E", "R"}));
  EXPECT_EQ(Letters(a, "ÖL übung"), (V{"Ö", "L", "Ü", "B", "U", "N", "G"}));
  // Decomposed umlauts (U + combining diaeresis) are the same letter.
  EXPECT_EQ(Letters(a, "U\xCC\x88"), (V{"Ü"}));
}

TEST(GermanAlphabetTest, UmlautsAndEszettAreTheirBaseLettersMovingDown) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  for (auto [letter, base] : {std::pair{"Ä", "A"}, {"Ö", "O"}, {"Ü", "U"}, {"ß", "S"}}) {
    const Gesture& g = a.letters[a.FindLetter(letter)].gesture;
    const Gesture& b = a.letters[a.FindLetter(base)].gesture;
    // The hold is the base letter's handshape, lower.
    for (int d = static_cast<int>(Dof::kHandY); d < kDofCount; ++d) {
      EXPECT_EQ(g.Hold()[d], b.Hold()[d]) << letter << " " << GetDofInfo(d).name;
    }
    EXPECT_LE(g.Hold()[Dof::kHandTy], b.Hold()[Dof::kHandTy] - 4) << letter;  // cm
    // It passes the base letter's hold on the way down, without stopping.
    ASSERT_GE(g.HoldIndex(), 1) << letter;
    EXPECT_EQ(g.phases[g.HoldIndex() - 1], b.Hold()) << letter;
  }
}

TEST(GermanAlphabetTest, JTurnsTheIHandAboutTheVerticalAxis) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  const Gesture& j = a.letters[a.FindLetter("J")].gesture;
  const Gesture& i = a.letters[a.FindLetter("I")].gesture;
  float turned = 0;
  for (int p = 1; p <= j.HoldIndex(); ++p) {
    EXPECT_EQ(j.phases[p][Dof::kHandTx], j.phases[0][Dof::kHandTx]);  // No sideways travel.
    if (p > 1) turned += std::fabs(j.phases[p][Dof::kHandY] - j.phases[p - 1][Dof::kHandY]);
  }
  EXPECT_GE(turned, 60.f);
  Phase j_shape = j.Hold(), i_shape = i.Hold();
  j_shape[Dof::kHandY] = i_shape[Dof::kHandY] = 0;
  EXPECT_EQ(j_shape, i_shape);  // The I hand, turned.
}

TEST(GermanAlphabetTest, TIsGsHandWithTheThumbOnTheIndex) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  const HandModel hand = testing::LoadBundledHand();
  const Phase& t = a.letters[a.FindLetter("T")].gesture.Hold();
  const Phase& g = a.letters[a.FindLetter("G")].gesture.Hold();
  for (int d = static_cast<int>(Dof::kIndex1z); d < kDofCount; ++d) {
    EXPECT_EQ(t[d], g[d]) << GetDofInfo(d).name;  // The fingers of G.
  }
  // How far the thumb tip is from the index's first knuckle (the PIP).
  auto thumb_to_knuckle = [&](const Phase& pose) {
    std::vector<Transform> n(hand.node_count());
    ComputeForwardKinematics(hand, pose, n.data(), hand.node_count());
    const int tip = hand.FindNode("thumb_3"), index = hand.FindNode("index_1");
    const Vec3 d = n[tip].Apply({0, hand.nodes()[tip].length, 0}) -
                   n[index].Apply({0, hand.nodes()[index].length, 0});
    return std::sqrt(Dot(d, d));
  };
  EXPECT_LT(thumb_to_knuckle(t), 0.03f);  // On the finger (its radius is ~1 cm)...
  EXPECT_LT(thumb_to_knuckle(t), 0.5f * thumb_to_knuckle(g));  // ...not beside it as in G.
}

TEST(GermanAlphabetTest, ReleaseTableSkipsAboutAsOftenAsThePaper) {
  const Alphabet a = *LoadAlphabet(kDir).value;
  const double share = double(a.release_table.SkipCount()) / (31 * 31);
  EXPECT_GT(share, 0.30);
  EXPECT_LT(share, 0.50);
}

}  // namespace
}  // namespace dactyl
