// SPDX-License-Identifier: MIT
#include "dactyl/motion/speller.h"

#include <gtest/gtest.h>

#include "dactyl/motion/timing.h"
#include "test_util.h"

namespace dactyl {
namespace {

class SpellerTest : public ::testing::Test {
 protected:
  void SetUp() override { alphabet_ = testing::LoadFixture(); }

  std::vector<std::string> Letters(const SpellResult& r) const {
    std::vector<std::string> out;
    for (const TimelineLetter& l : r.timeline.letters) {
      out.push_back(alphabet_.letters[l.letter_id].name);
    }
    return out;
  }
  const Gesture& GestureOf(const std::string& name) const {
    return alphabet_.letters[alphabet_.FindLetter(name)].gesture;
  }
  Alphabet alphabet_;
};

using Names = std::vector<std::string>;

TEST_F(SpellerTest, MatchesCaseInsensitively) {
  EXPECT_EQ(Letters(Spell("HELLO", alphabet_)), (Names{"H", "E", "L", "L", "O"}));
  const SpellResult lower = Spell("hello", alphabet_);
  const SpellResult upper = Spell("HELLO", alphabet_);
  ASSERT_EQ(lower.timeline.keys.size(), upper.timeline.keys.size());
  EXPECT_FLOAT_EQ(lower.timeline.Duration(), upper.timeline.Duration());
  EXPECT_TRUE(lower.skipped.empty());
}

TEST_F(SpellerTest, LongestMatchWins) {
  EXPECT_EQ(Letters(Spell("CHA", alphabet_)), (Names{"CH", "A"}));
  EXPECT_EQ(Letters(Spell("cha", alphabet_)), (Names{"CH", "A"}));
  EXPECT_EQ(Letters(Spell("CA", alphabet_)), (Names{"C", "A"}));
  EXPECT_EQ(Letters(Spell("CCH", alphabet_)), (Names{"C", "CH"}));
  // A letter never spans a word boundary.
  EXPECT_EQ(Letters(Spell("C H", alphabet_)), (Names{"C", "H"}));
}

TEST_F(SpellerTest, FoldsNonAsciiLettersAndNormalizes) {
  EXPECT_EQ(Letters(Spell("Š", alphabet_)), (Names{"Š"}));
  EXPECT_EQ(Letters(Spell("š", alphabet_)), (Names{"Š"}));
  // s + combining caron is the same letter after NFC.
  EXPECT_EQ(Letters(Spell("s\xCC\x8C", alphabet_)), (Names{"Š"}));
  EXPECT_EQ(FoldForMatching("ŠČŘ"), "ščř");
  EXPECT_EQ(FoldForMatching("ß"), "ß");  // Simple folding: ß is not ss.
}

TEST_F(SpellerTest, ReportsSkippedCharactersWithTheirBytes) {
  const SpellResult r = Spell(
      "A1Ö\xFF"
      "B",
      alphabet_);
  EXPECT_EQ(Letters(r), (Names{"A", "B"}));
  ASSERT_EQ(r.skipped.size(), 3u);
  EXPECT_EQ(r.skipped[0].offset, 1u);
  EXPECT_EQ(r.skipped[0].length, 1u);
  EXPECT_EQ(r.skipped[1].offset, 2u);
  EXPECT_EQ(r.skipped[1].length, 2u);  // Ö is two bytes.
  EXPECT_EQ(r.skipped[2].reason, SkippedText::Reason::kInvalidUtf8);
  EXPECT_EQ(r.skipped[2].offset, 4u);
  // Skipped characters do not end the word.
  EXPECT_FALSE(r.timeline.letters[0].word_end);
  EXPECT_EQ(r.timeline.letters[1].text_offset, 5u);
}

TEST_F(SpellerTest, LetterThatFailedToLoadIsSkippedAsSuch) {
  alphabet_.letters[alphabet_.FindLetter("B")].loaded = false;
  const SpellResult r = Spell("ABA", alphabet_);
  EXPECT_EQ(Letters(r), (Names{"A", "A"}));
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_EQ(r.skipped[0].reason, SkippedText::Reason::kLetterNotLoaded);
}

TEST_F(SpellerTest, EmptyTextGivesAnEmptyTimeline) {
  for (const char* text : {"", "   ", "...", "\n\t"}) {
    const SpellResult r = Spell(text, alphabet_);
    EXPECT_TRUE(r.timeline.keys.empty()) << text;
    EXPECT_EQ(r.timeline.Duration(), 0);
  }
}

TEST_F(SpellerTest, TransitionTimesFollowTheBiggestJointDifference) {
  // A -> B skips A's release in the fixture's table.
  const SpellResult r = Spell("AB", alphabet_);
  const TimelineLetter& a = r.timeline.letters[0];
  const TimelineLetter& b = r.timeline.letters[1];
  EXPECT_FALSE(a.release_played);
  EXPECT_FLOAT_EQ(a.hold_start, 0);
  EXPECT_FLOAT_EQ(a.hold_end, alphabet_.timing.hold);
  EXPECT_FLOAT_EQ(b.start, a.hold_end);
  EXPECT_FLOAT_EQ(
      b.hold_start - b.start,
      TransitionDuration(GestureOf("A").Hold(), GestureOf("B").Hold(), alphabet_.timing));
  // B is the last letter: held longer, then released.
  EXPECT_TRUE(b.word_end);
  EXPECT_FLOAT_EQ(b.hold_end - b.hold_start,
                  alphabet_.timing.hold * alphabet_.timing.word_end_hold_factor);
  EXPECT_TRUE(b.release_played);
  EXPECT_FLOAT_EQ(
      r.timeline.Duration() - b.hold_end,
      TransitionDuration(GestureOf("B").Hold(), GestureOf("B").Release(), alphabet_.timing));
}

TEST_F(SpellerTest, TheReleaseTableDecidesEachRelease) {
  // B -> C is not listed: the release of B is played, through its phase.
  const SpellResult r = Spell("BC", alphabet_);
  EXPECT_TRUE(r.timeline.letters[0].release_played);
  bool saw_release = false;
  for (const TimelineKey& k : r.timeline.keys) {
    if (k.letter == 0 && k.phase == 1) {
      saw_release = true;
      EXPECT_EQ(k.pose, GestureOf("B").Release());
      EXPECT_FALSE(k.stop);  // The hand moves through the release.
    }
  }
  EXPECT_TRUE(saw_release);
  alphabet_.release_table.SetSkipped("B", "C", true);
  EXPECT_FALSE(Spell("BC", alphabet_).timeline.letters[0].release_played);
}

TEST_F(SpellerTest, WordsEndWithALongerHoldAndAPause) {
  const SpellResult r = Spell("AB CA", alphabet_);
  const auto& l = r.timeline.letters;
  ASSERT_EQ(l.size(), 4u);
  EXPECT_FALSE(l[0].word_end);
  EXPECT_TRUE(l[1].word_end);
  EXPECT_FALSE(l[2].word_end);
  const TimingSettings& t = alphabet_.timing;
  EXPECT_FLOAT_EQ(l[0].hold_end - l[0].hold_start, t.hold);
  EXPECT_FLOAT_EQ(l[1].hold_end - l[1].hold_start, t.hold * t.word_end_hold_factor);
  // B -> C plays the release, then pauses at it.
  const float release = TransitionDuration(GestureOf("B").Hold(), GestureOf("B").Release(), t);
  EXPECT_FLOAT_EQ(l[1].end - l[1].hold_end, release + t.word_pause);
  EXPECT_FLOAT_EQ(l[2].start, l[1].end);
}

TEST_F(SpellerTest, PunctuationPauses) {
  const TimingSettings& t = alphabet_.timing;
  auto gap = [&](const char* text) {
    const SpellResult r = Spell(text, alphabet_);
    return r.timeline.letters[0].end - r.timeline.letters[0].hold_end;
  };
  // A -> B skips the release, so the gap is the pause alone.
  EXPECT_FLOAT_EQ(gap("AB"), 0);
  EXPECT_FLOAT_EQ(gap("A B"), t.word_pause);
  EXPECT_FLOAT_EQ(gap("A, B"), t.clause_pause);
  EXPECT_FLOAT_EQ(gap("A. B"), t.sentence_pause);
  EXPECT_FLOAT_EQ(gap("A?B"), t.sentence_pause);
  EXPECT_NEAR(t.sentence_pause, 0.5f, 1e-6);
}

TEST_F(SpellerTest, DoubledLettersSlideToTheDominantSide) {
  const SpellResult r = Spell("ALLL", alphabet_);
  const auto& l = r.timeline.letters;
  ASSERT_EQ(l.size(), 4u);
  EXPECT_FALSE(l[1].doubled);
  EXPECT_TRUE(l[2].doubled);
  EXPECT_TRUE(l[3].doubled);
  auto hold_tx = [&](int letter) {
    for (const TimelineKey& k : r.timeline.keys) {
      if (k.letter == letter && k.stop) return k.pose[Dof::kHandTx];
    }
    return 999.f;
  };
  const float slide = alphabet_.timing.double_letter_slide;
  EXPECT_FLOAT_EQ(hold_tx(1), 0);
  EXPECT_FLOAT_EQ(hold_tx(2), -slide);  // Right hand: toward the signer's right.
  EXPECT_FLOAT_EQ(hold_tx(3), 0);       // A third one comes back.
  alphabet_.handedness = Handedness::kLeft;
  const SpellResult left = Spell("LL", alphabet_);
  EXPECT_FLOAT_EQ(left.timeline.keys.back().pose[Dof::kHandTx], slide);
  // Across a word boundary the letter is not a double.
  EXPECT_FALSE(Spell("L L", alphabet_).timeline.letters[1].doubled);
}

TEST_F(SpellerTest, LeadingPhasesAreMovedThroughWithoutStopping) {
  const SpellResult r = Spell("AJ", alphabet_);
  std::vector<const TimelineKey*> j;
  for (const TimelineKey& k : r.timeline.keys) {
    if (k.letter == 1) j.push_back(&k);
  }
  // Phases 0, 1, 2 (leading), 3 (hold: arrive and leave), 4 (release).
  ASSERT_EQ(j.size(), 6u);
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(j[p]->phase, p);
    EXPECT_FALSE(j[p]->stop) << p;
  }
  EXPECT_EQ(j[3]->phase, 3);
  EXPECT_TRUE(j[3]->stop);
  EXPECT_TRUE(j[4]->stop);
  EXPECT_EQ(j[5]->phase, 4);
}

TEST_F(SpellerTest, SpeedFactorScalesEveryDuration) {
  const SpellResult normal = Spell("HELLO, BOB", alphabet_);
  SpellOptions fast;
  fast.speed = 2;
  const SpellResult doubled = Spell("HELLO, BOB", alphabet_, fast);
  EXPECT_NEAR(doubled.timeline.Duration() * 2, normal.timeline.Duration(), 1e-4);
  SpellOptions silly;
  silly.speed = 1000;
  EXPECT_NEAR(Spell("HELLO", alphabet_, silly).timeline.Duration() * kMaxSpeed,
              Spell("HELLO", alphabet_).timeline.Duration(), 1e-4);
}

TEST_F(SpellerTest, KeysAreInTimeOrderAndLettersCoverTheTimeline) {
  std::string text;
  for (int i = 0; i < 500; ++i) text += i % 7 == 6 ? ' ' : "ABCEHJLOA"[i % 9];
  const SpellResult r = Spell(text, alphabet_);
  for (size_t i = 1; i < r.timeline.keys.size(); ++i) {
    ASSERT_GE(r.timeline.keys[i].time, r.timeline.keys[i - 1].time);
  }
  for (size_t i = 1; i < r.timeline.letters.size(); ++i) {
    EXPECT_FLOAT_EQ(r.timeline.letters[i].start, r.timeline.letters[i - 1].end);
    EXPECT_LE(r.timeline.letters[i].start, r.timeline.letters[i].hold_start);
    EXPECT_LT(r.timeline.letters[i].hold_start, r.timeline.letters[i].hold_end);
  }
  EXPECT_FLOAT_EQ(r.timeline.letters.back().end, r.timeline.Duration());
}

}  // namespace
}  // namespace dactyl
