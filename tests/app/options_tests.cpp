// SPDX-License-Identifier: MIT
#include "dactyl/app/options.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace dactyl::app {
namespace {

TEST(ArgsTest, NumbersAreDecimal) {
  float v = 0;
  EXPECT_TRUE(ParseNumber("2", 0, 10, &v));
  EXPECT_EQ(v, 2);
  EXPECT_TRUE(ParseNumber("-0.5", -1, 1, &v));
  EXPECT_EQ(v, -0.5f);
  EXPECT_TRUE(ParseNumber(".5", 0, 1, &v));
  EXPECT_EQ(v, 0.5f);
  EXPECT_TRUE(ParseNumber("1e2", 0, 1000, &v));
  EXPECT_EQ(v, 100);
  EXPECT_TRUE(ParseNumber("+3", 0, 10, &v));
  EXPECT_EQ(v, 3);
}

TEST(ArgsTest, NumbersRejectHexInfinityNanAndSpaces) {
  float v = 7;
  for (const char* text :
       {"0x1p0", "0x10", "inf", "-inf", "infinity", "nan", "NAN",  " 1",  "1 ",    "\t1",
        "1\n",   "",     "-",   ".",    "1e",       "e5",  "1..2", "1,5", "1e999", "2x"}) {
    EXPECT_FALSE(ParseNumber(text, -1e30f, 1e30f, &v)) << "'" << text << "'";
  }
  EXPECT_EQ(v, 7) << "a rejected number leaves the value alone";
  EXPECT_FALSE(ParseNumber("11", 0, 10, &v));
}

TEST(ArgsTest, WholeNumbersRejectFractionsAndExponents) {
  int v = 7;
  EXPECT_TRUE(ParseInteger("25", 1, 120, &v));
  EXPECT_EQ(v, 25);
  for (const char* text : {"1e9", "3.5", "25.0", "0x19", " 25", "25 ", "", "inf", "nan", "121", "0",
                           "99999999999999999999", "-1"}) {
    EXPECT_FALSE(ParseInteger(text, 1, 120, &v)) << "'" << text << "'";
  }
  EXPECT_EQ(v, 25);
}

TEST(ArgsTest, SizesDoNotOverflow) {
  int w = 0, h = 0;
  EXPECT_TRUE(ParseSize("160x120", 16, 8192, &w, &h));
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  EXPECT_TRUE(ParseSize("64X64", 16, 8192, &w, &h));
  // 4294967312 is 2^32 + 16: sscanf's %d took it as 16.
  for (const char* text :
       {"4294967312x16", "16x4294967312", "16x16x", "16 x16", "16x 16", " 16x16", "16x16 ",
        "0x10x16", "16.0x16", "1e2x16", "x16", "16x", "15x16", "8193x16"}) {
    EXPECT_FALSE(ParseSize(text, 16, 8192, &w, &h)) << "'" << text << "'";
  }
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 64);
}

// Args as a program would get them from `words` (after the program name).
Args Parse(std::vector<std::string> words) {
  std::vector<char*> argv{const_cast<char*>("program")};
  for (std::string& w : words) argv.push_back(w.data());
  Args args;
  EXPECT_TRUE(ParseArgs(static_cast<int>(argv.size()), argv.data(), 1,
                        {"--speed", "--view", "--frames", "--size", "--fps", "--samples"}, {},
                        &args));
  return args;
}

// What `fn` printed on stderr.
template <typename Fn>
std::string Stderr(Fn fn) {
  ::testing::internal::CaptureStderr();
  fn();
  return ::testing::internal::GetCapturedStderr();
}

TEST(SharedOptionsTest, AbsentOptionsLeaveTheDefaults) {
  const Args args = Parse({});
  float speed = 1.5f;
  int frames = -1, fps = 25, w = 1280, h = 800;
  std::optional<gl::View> view;
  EXPECT_TRUE(SpeedOption(args, &speed, "p") && FramesOption(args, &frames, "p") &&
              FpsOption(args, 120, &fps, "p") && SizeOption(args, 160, 160, &w, &h, "p") &&
              ViewOption(args, &view, "p"));
  EXPECT_EQ(speed, 1.5f);
  EXPECT_EQ(frames, -1);
  EXPECT_EQ(fps, 25);
  EXPECT_EQ(w, 1280);
  EXPECT_FALSE(view.has_value());
}

TEST(SharedOptionsTest, GoodValuesAreTaken) {
  const Args args = Parse({"--speed", "10", "--frames", "1000000", "--fps", "60", "--size",
                           "640x480", "--view", "side"});
  float speed = 1;
  int frames = -1, fps = 25, w = 0, h = 0;
  std::optional<gl::View> view;
  EXPECT_TRUE(SpeedOption(args, &speed, "p"));
  EXPECT_TRUE(FramesOption(args, &frames, "p"));
  EXPECT_TRUE(FpsOption(args, 60, &fps, "p"));
  // The editor's least size: 640x480 was refused as "at least 640x480"
  // when one least side held for both.
  EXPECT_TRUE(SizeOption(args, 640, 480, &w, &h, "p"));
  EXPECT_TRUE(ViewOption(args, &view, "p"));
  EXPECT_EQ(speed, 10);
  EXPECT_EQ(frames, 1000000);
  EXPECT_EQ(fps, 60);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_EQ(view, gl::View::kSide);
}

// --samples: none, or a power of two up to 16; anything else (1, 3, 32,
// "8x", a sign) is refused with one message and leaves the default.
TEST(SharedOptionsTest, SamplesAreOffOrAPowerOfTwo) {
  for (const char* good : {"0", "2", "4", "8", "16"}) {
    int samples = kDefaultSamples;
    EXPECT_TRUE(SamplesOption(Parse({"--samples", good}), &samples, "p")) << good;
    EXPECT_EQ(samples, std::stoi(good));
  }
  int samples = kDefaultSamples;
  EXPECT_TRUE(SamplesOption(Parse({}), &samples, "p"));
  EXPECT_EQ(samples, 8);
  for (const char* bad : {"1", "3", "32", "8x", "-2", "", "0x8"}) {
    EXPECT_EQ(Stderr([&] {
                EXPECT_FALSE(SamplesOption(Parse({"--samples", bad}), &samples, "dactyl-play"));
              }),
              std::string("dactyl-play: --samples must be 0, 2, 4, 8 or 16, not '") + bad + "'\n");
    EXPECT_EQ(samples, 8);
  }
}

// Each program says the same thing about the same mistake, naming itself,
// the option, what it takes and what it got.
TEST(SharedOptionsTest, BadValuesAreRefusedWithOneMessageEach) {
  float speed = 1;
  int frames = -1, fps = 25, w = 1280, h = 800;
  std::optional<gl::View> view;
  EXPECT_EQ(Stderr([&] {
              EXPECT_FALSE(SpeedOption(Parse({"--speed", "11"}), &speed, "dactyl-play"));
            }),
            "dactyl-play: --speed takes a number from 0.1 to 10, not '11'\n");
  EXPECT_EQ(Stderr([&] {
              EXPECT_FALSE(FramesOption(Parse({"--frames", "0"}), &frames, "dactyl-editor"));
            }),
            "dactyl-editor: --frames takes a whole number from 1 to 1000000, not '0'\n");
  EXPECT_EQ(Stderr([&] {
              EXPECT_FALSE(FpsOption(Parse({"--fps", "121"}), 120, &fps, "dactyl"));
            }),
            "dactyl: --fps takes a whole number from 1 to 120, not '121'\n");
  EXPECT_EQ(
      Stderr([&] {
        EXPECT_FALSE(SizeOption(Parse({"--size", "640x479"}), 640, 480, &w, &h, "dactyl-editor"));
      }),
      "dactyl-editor: --size must be WIDTHxHEIGHT, from 640x480 to 8192x8192, not '640x479'\n");
  EXPECT_EQ(
      Stderr([&] {
        EXPECT_FALSE(SizeOption(Parse({"--size", "100x100"}), 160, 160, &w, &h, "dactyl-play"));
      }),
      "dactyl-play: --size must be WIDTHxHEIGHT, from 160x160 to 8192x8192, not '100x100'\n");
  EXPECT_EQ(Stderr([&] {
              EXPECT_FALSE(ViewOption(Parse({"--view", "under"}), &view, "dactyl-editor"));
            }),
            "dactyl-editor: --view must be viewer, signer, side or top, not 'under'\n");
  EXPECT_EQ(speed, 1);
  EXPECT_EQ(frames, -1);
  EXPECT_EQ(fps, 25);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 800);
  EXPECT_FALSE(view.has_value());
}

}  // namespace
}  // namespace dactyl::app
