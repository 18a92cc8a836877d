// SPDX-License-Identifier: MIT
// The letter strip's layout (shared by the ImGui strip and exported frames)
// and the strip drawn into frames.
#include <gtest/gtest.h>

#include <string>

#include "dactyl/app/output_caps.h"
#include "dactyl/app/strip_image.h"
#include "dactyl/app/text_strip_layout.h"
#include "dactyl/motion/speller.h"
#include "test_util.h"

namespace dactyl::app {
namespace {

// Every character 10 pixels wide.
float TenEach(const char* b, const char* e) { return 10.f * float(e - b); }

TEST(TextStripLayoutTest, PiecesCoverTheTextInOrder) {
  const Alphabet a = testing::LoadFixture();
  const std::string text = "AB, C!";
  const SpellResult spelled = Spell(text, a);
  const std::vector<StripPiece> pieces = StripPieces(text, spelled);
  size_t at = 0;
  int letters = 0;
  for (const StripPiece& p : pieces) {
    EXPECT_EQ(p.begin, at);
    EXPECT_GT(p.end, p.begin);
    at = p.end;
    if (p.kind == StripPieceKind::kLetter) EXPECT_EQ(p.letter, letters++);
  }
  EXPECT_EQ(at, text.size());
  EXPECT_EQ(letters, static_cast<int>(spelled.timeline.letters.size()));
}

TEST(TextStripLayoutTest, ALongTextScrollsTheCurrentLetterToTheMiddle) {
  const Alphabet a = testing::LoadFixture();
  const std::string text(40, 'A');
  const SpellResult spelled = Spell(text, a);
  // 40 letters of 11 px (a letter's one-pixel gap) in 100 px.
  const StripLayout start = LayOutStrip(text, spelled, 0, 100, TenEach);
  EXPECT_EQ(start.scroll, 0);
  const StripLayout middle = LayOutStrip(text, spelled, 20, 100, TenEach);
  const float centre = (middle.x[20] + middle.x[21]) / 2 - middle.scroll;
  EXPECT_NEAR(centre, 50, 0.5);
  const StripLayout end = LayOutStrip(text, spelled, 39, 100, TenEach);
  EXPECT_EQ(end.scroll, end.x.back() - 100);  // Never past the text's end.
  const StripLayout fits = LayOutStrip("AB", Spell("AB", a), 1, 100, TenEach);
  EXPECT_EQ(fits.scroll, 0);
}

TEST(TextStripLayoutTest, ColoursSaySpelledCurrentAndSkipped) {
  StripPiece letter{0, 1, StripPieceKind::kLetter, 2};
  EXPECT_EQ(StripPieceColor(letter, 2), kStripCurrentText);
  EXPECT_EQ(StripPieceColor(letter, 3), kStripSpelled);
  EXPECT_EQ(StripPieceColor(letter, 1), kStripText);
  EXPECT_EQ(StripPieceColor(letter, -1), kStripText);
  EXPECT_EQ(StripPieceColor({0, 1, StripPieceKind::kSkipped, -1}, 2), kStripSkipped);
}

TEST(StripBandTest, DrawsTheBandAboveTheHand) {
  gl::TextRasterizer font;
  const std::string font_path = gl::FindDefaultFont(DACTYL_SOURCE_DIR);
  ASSERT_FALSE(font_path.empty()) << "fonts-dejavu-core is not installed";
  ASSERT_FALSE(font.Load(font_path).HasErrors());
  const Alphabet a = testing::LoadFixture();
  const std::string text = "ABC";
  const SpellResult spelled = Spell(text, a);
  const StripBand band(font, text, spelled, 200, 300);
  EXPECT_EQ(band.height(), 30);
  EXPECT_EQ(band.hand_height(), 270);
  const gl::Image hand(200, band.hand_height(), 0x204060ff);
  const gl::Image frame = band.Compose(hand, 1);
  ASSERT_EQ(frame.width, 200);
  ASSERT_EQ(frame.height, 300);
  // The hand's picture below, untouched.
  EXPECT_EQ(frame.Pixel(100, 299)[2], 0x60);
  EXPECT_EQ(frame.Pixel(0, band.height())[0], 0x20);
  // The band: its background, dark text and the current letter's box.
  int background = 0, box = 0, ink = 0;
  for (int y = 0; y < band.height(); ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const uint8_t* p = frame.Pixel(x, y);
      background += p[0] == 0xf0 && p[1] == 0xf0 && p[2] == 0xf2;
      box += p[0] == 0xff && p[1] == 0xc4 && p[2] == 0x3c;
      ink += p[0] < 0x80 && p[1] < 0x80 && p[2] < 0x80;
    }
  }
  EXPECT_GT(background, 200 * 30 / 2);
  EXPECT_GT(box, 20);
  EXPECT_GT(ink, 20);
  // No current letter: no box.
  const gl::Image none = band.Compose(hand, -1);
  int none_box = 0;
  for (int y = 0; y < band.height(); ++y) {
    for (int x = 0; x < none.width; ++x) {
      const uint8_t* p = none.Pixel(x, y);
      none_box += p[0] == 0xff && p[1] == 0xc4 && p[2] == 0x3c;
    }
  }
  EXPECT_EQ(none_box, 0);
}

TEST(VideoFrameCountTest, AVideoLastsAsLongAsTheSpellingWithinAFrame) {
  for (const double duration : {0.0, 0.04, 1.0, 1.414, 2.018, 37.5}) {
    for (const int fps : {1, 24, 25, 30, 60}) {
      const double frames = VideoFrameCount(duration, fps);
      EXPECT_GE(frames, 1);
      EXPECT_EQ(frames, std::max(1.0, FrameCount(duration, fps) - 1));
      EXPECT_LE(std::abs(frames / fps - duration), 1.0 / fps + 1e-9) << duration << " " << fps;
      EXPECT_GE(frames / fps, duration - 1e-9);  // The spelling is covered.
    }
  }
}

}  // namespace
}  // namespace dactyl::app
