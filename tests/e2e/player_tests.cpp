// SPDX-License-Identifier: MIT
// The player, end to end: started under Xvfb with a scripted text, it runs
// a fixed number of frames, saves a screenshot and exits 0. Also the
// player's state without a window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "dactyl/app/player_state.h"
#include "dactyl/gl/image.h"
#include "test_util.h"

namespace dactyl {
namespace {

TEST(PlayerStateTest, AppendingKeepsThePlayhead) {
  const Alphabet alphabet = testing::LoadFixture();
  app::PlayerState state(alphabet);
  state.SetText("AB");
  state.Advance(0.2f);
  EXPECT_FLOAT_EQ(state.time(), 0.2f);
  state.Append("L");
  EXPECT_FLOAT_EQ(state.time(), 0.2f);
  EXPECT_EQ(state.spelled().timeline.letters.size(), 3u);
  state.Advance(100);
  EXPECT_TRUE(state.finished());
  const float end = state.time();
  state.Append("O");  // Typed after the end: spelled from there.
  EXPECT_FLOAT_EQ(state.time(), end);
  EXPECT_FALSE(state.finished());
  state.Backspace();
  EXPECT_EQ(state.text(), "ABL");
  state.Append("Š");
  state.Backspace();  // One code point, not one byte.
  EXPECT_EQ(state.text(), "ABL");
}

TEST(PlayerStateTest, PauseSpeedAndRestart) {
  const Alphabet alphabet = testing::LoadFixture();
  app::PlayerState state(alphabet);
  state.SetText("HELLO");
  state.Advance(0.5f);
  state.TogglePause();
  state.Advance(1);
  EXPECT_FLOAT_EQ(state.time(), 0.5f);
  state.TogglePause();
  const float duration = state.spelled().timeline.Duration();
  state.ScaleSpeed(2);
  EXPECT_FLOAT_EQ(state.time(), 0.25f);  // Same point of the text.
  EXPECT_NEAR(state.spelled().timeline.Duration(), duration / 2, 1e-4);
  state.Restart();
  EXPECT_EQ(state.time(), 0);
}

TEST(PlayerStateTest, SeekIsHeldToTheTimeline) {
  const Alphabet alphabet = testing::LoadFixture();
  app::PlayerState state(alphabet);
  state.SetText("HOLA");
  const Timeline& t = state.spelled().timeline;
  state.TogglePause();
  state.Seek(t.letters[2].hold_start);  // As a click on L in the strip.
  Phase pose;
  EXPECT_EQ(state.Sample(&pose).letter, 2);
  EXPECT_TRUE(state.paused());  // Seeking does not start or stop playback.
  state.Seek(-1);
  EXPECT_EQ(state.time(), 0);
  state.Seek(1e9f);
  EXPECT_EQ(state.time(), t.Duration());
  state.Seek(std::nanf(""));
  EXPECT_EQ(state.time(), 0);
}

int RunPlayer(const std::string& arguments) {
  const std::string command = "xvfb-run -a -s '-screen 0 1280x800x24' '" +
                              std::string(DACTYL_PLAY) + "' --alphabet '" + testing::FixtureDir() +
                              "' " + arguments;
  return std::system(command.c_str());
}

TEST(PlayerSmokeTest, RunsScriptedFramesAndSavesAScreenshot) {
  testing::TempDir dir;
  const std::string shot = dir.File("player.png");
  ASSERT_EQ(RunPlayer("--size 960x600 --frames 40 --screenshot '" + shot + "' HELLO"), 0);
  const Result<gl::Image> image = gl::ReadPng(shot);
  ASSERT_TRUE(image.ok()) << image.problems.ToString();
  EXPECT_EQ(image.value->width, 960);
  EXPECT_EQ(image.value->height, 600);
  // Not blank: the hand covers a good part of the window...
  EXPECT_GT(gl::NonBackgroundFraction(*image.value, 40), 0.08);
  // ...and the text strip across the top has dark text on it.
  int dark = 0;
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 300; ++x) dark += image.value->Pixel(x, y)[0] < 90;
  }
  EXPECT_GT(dark, 30);
}

// --samples 0: the same frame without multisampling. Its edges are hard:
// along a row of the viewport, a pixel is the background's colour or the
// hand's, with few between (a multisampled edge pixel is a blend of the
// two: near the background's colour, but not it).
TEST(PlayerSmokeTest, SamplesZeroTurnsMultisamplingOff) {
  testing::TempDir dir;
  const auto blended = [](const gl::Image& image) {
    int n = 0;
    for (int y = image.height / 4; y < image.height * 3 / 4; ++y) {
      const unsigned char* background = image.Pixel(2, y);
      for (int x = 0; x < image.width; ++x) {
        const unsigned char* p = image.Pixel(x, y);
        int d = 0;
        for (int c = 0; c < 3; ++c) d += std::abs(p[c] - background[c]);
        n += d > 6 && d < 80;
      }
    }
    return n;
  };
  int counted[2] = {0, 0};
  for (int off = 0; off < 2; ++off) {
    const std::string shot = dir.File(off ? "off.png" : "on.png");
    ASSERT_EQ(RunPlayer(std::string("--size 320x240 --frames 20 --mesh segments ") +
                        (off ? "--samples 0 " : "") + "--screenshot '" + shot + "' A"),
              0);
    const Result<gl::Image> image = gl::ReadPng(shot);
    ASSERT_TRUE(image.ok()) << image.problems.ToString();
    EXPECT_GT(gl::NonBackgroundFraction(*image.value, 40), 0.05);
    counted[off] = blended(*image.value);
  }
  EXPECT_LT(counted[1] * 2, counted[0])
      << "pixels between the background and the hand: " << counted[0] << " with 8 samples, "
      << counted[1] << " with none";
}

TEST(EditorSmokeTest, OpensTheBundledAlphabetAndDrawsItsPanels) {
  testing::TempDir dir;
  const std::string shot = dir.File("editor.png");
  const std::string command =
      "DACTYL_RECOVERY_DIR='" + dir.path() + "' XDG_CONFIG_HOME='" + dir.path() +
      "' xvfb-run -a -s '-screen 0 1280x800x24' '" + std::string(DACTYL_EDITOR) +
      "' international --size 1280x800 --frames 20 --screenshot '" + shot + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const Result<gl::Image> image = gl::ReadPng(shot);
  ASSERT_TRUE(image.ok()) << image.problems.ToString();
  EXPECT_EQ(image.value->width, 1280);
  // The hand in the middle, text in the panels at the sides.
  gl::Image middle(400, 300);
  for (int y = 0; y < 300; ++y) {
    for (int x = 0; x < 400; ++x) {
      std::copy(image.value->Pixel(440 + x, 200 + y), image.value->Pixel(440 + x, 200 + y) + 4,
                middle.Pixel(x, y));
    }
  }
  EXPECT_GT(gl::NonBackgroundFraction(middle, 40), 0.05);
  int dark = 0;
  for (int y = 100; y < 500; ++y) {
    for (int x = 1000; x < 1270; ++x) dark += image.value->Pixel(x, y)[0] < 90;
  }
  EXPECT_GT(dark, 200);  // The slider labels.
}

// The selected letter is centred in the viewport whichever way it points:
// P's fingers down, H's sideways, A's up; right and left hands.
TEST(EditorSmokeTest, TheSelectedLetterIsFramedInTheViewport) {
  testing::TempDir dir;
  for (const std::string letter : {"P", "H", "A"}) {
    for (const std::string hand : {"", " --left"}) {
      const std::string shot = dir.File(letter + (hand.empty() ? "" : "_left") + ".png");
      const std::string command = "DACTYL_RECOVERY_DIR='" + dir.path() + "' XDG_CONFIG_HOME='" +
                                  dir.path() + "' xvfb-run -a -s '-screen 0 1280x800x24' '" +
                                  std::string(DACTYL_EDITOR) + "' international --letter " +
                                  letter + hand + " --size 1280x800 --frames 10 " +
                                  "--screenshot '" + shot + "' > /dev/null";
      ASSERT_EQ(std::system(command.c_str()), 0);
      const Result<gl::Image> image = gl::ReadPng(shot);
      ASSERT_TRUE(image.ok()) << image.problems.ToString();
      // The viewport at 1280x800: between the side panels, above the
      // timeline. Skin is much redder than the grey-blue background.
      constexpr int kLeft = 250, kRight = 880, kTop = 22, kBottom = 580;
      int top = kBottom, left = kRight, right = kLeft;
      for (int y = kTop; y < kBottom; ++y) {
        for (int x = kLeft; x < kRight; ++x) {
          // Not the orientation indicator in the bottom-left corner (its
          // thumb axis is red).
          if (x < kLeft + 100 && y > kBottom - 100) continue;
          const unsigned char* p = image.value->Pixel(x, y);
          if (p[0] > 150 && p[0] - p[2] > 40) {
            top = std::min(top, y);
            left = std::min(left, x);
            right = std::max(right, x);
          }
        }
      }
      const std::string what = letter + hand;
      EXPECT_LT(top, (kTop + kBottom) / 2) << what << ": the hand sinks to the bottom";
      EXPECT_GT(top, kTop + 10) << what << ": the hand runs out at the top";
      EXPECT_GT(left, kLeft + 10) << what << ": cut at the left";
      EXPECT_LT(right, kRight - 10) << what << ": cut at the right";
    }
  }
}

TEST(EditorSmokeTest, ABrokenAlphabetOpensWithoutCrashing) {
  testing::TempDir dir;
  const std::string command = "DACTYL_RECOVERY_DIR='" + dir.path() + "' XDG_CONFIG_HOME='" +
                              dir.path() + "' xvfb-run -a -s '-screen 0 1280x800x24' '" +
                              std::string(DACTYL_EDITOR) + "' '" +
                              testing::TestData("broken_alphabet") +
                              "' --frames 10 --screenshot '" + dir.File("broken.png") + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_TRUE(gl::ReadPng(dir.File("broken.png")).ok());
}

TEST(PlayerSmokeTest, BadArgumentsFailCleanly) {
  EXPECT_NE(RunPlayer("--frames 0 A"), 0);
  EXPECT_NE(RunPlayer("--view sideways A"), 0);
}

}  // namespace
}  // namespace dactyl
