// SPDX-License-Identifier: MIT
#include "dactyl/args.h"

#include <gtest/gtest.h>

#include <string>

namespace dactyl::cli {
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
  for (const char* text : {"0x1p0", "0x10", "inf", "-inf", "infinity", "nan", "NAN",
                           " 1", "1 ", "\t1", "1\n", "", "-", ".", "1e", "e5", "1..2",
                           "1,5", "1e999", "2x"}) {
    EXPECT_FALSE(ParseNumber(text, -1e30f, 1e30f, &v)) << "'" << text << "'";
  }
  EXPECT_EQ(v, 7) << "a rejected number leaves the value alone";
  EXPECT_FALSE(ParseNumber("11", 0, 10, &v));
}

TEST(ArgsTest, WholeNumbersRejectFractionsAndExponents) {
  int v = 7;
  EXPECT_TRUE(ParseInteger("25", 1, 120, &v));
  EXPECT_EQ(v, 25);
  for (const char* text : {"1e9", "3.5", "25.0", "0x19", " 25", "25 ", "", "inf", "nan",
                           "121", "0", "99999999999999999999", "-1"}) {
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
  for (const char* text : {"4294967312x16", "16x4294967312", "16x16x", "16 x16",
                           "16x 16", " 16x16", "16x16 ", "0x10x16", "16.0x16", "1e2x16",
                           "x16", "16x", "15x16", "8193x16"}) {
    EXPECT_FALSE(ParseSize(text, 16, 8192, &w, &h)) << "'" << text << "'";
  }
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 64);
}

}  // namespace
}  // namespace dactyl::cli
