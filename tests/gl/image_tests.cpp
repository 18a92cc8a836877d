// SPDX-License-Identifier: MIT
#include "dactyl/gl/image.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include "dactyl/gl/gif_writer.h"
#include "dactyl/gl/text_raster.h"
#include "test_util.h"

namespace dactyl::gl {
namespace {

TEST(ImageTest, PngRoundTrip) {
  Image image(7, 5, 0x102030ff);
  image.Pixel(3, 2)[0] = 250;
  testing::TempDir dir;
  ASSERT_FALSE(WritePng(dir.File("a.png"), image).HasErrors());
  const Result<Image> back = ReadPng(dir.File("a.png"));
  ASSERT_TRUE(back.ok()) << back.problems.ToString();
  EXPECT_EQ(back.value->width, 7);
  EXPECT_EQ(back.value->rgba, image.rgba);
}

TEST(ImageTest, ReadingAMissingOrBrokenPngIsAnError) {
  EXPECT_FALSE(ReadPng("/nonexistent.png").ok());
  testing::TempDir dir;
  testing::WriteAll(dir.File("bad.png"), "not a png");
  const Result<Image> r = ReadPng(dir.File("bad.png"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.problems[0].message.find("not a readable image"), std::string::npos);
}

TEST(ImageTest, ReadsAJpegAndShrinksKeepingTheAspect) {
  const Result<Image> jpeg = ReadImage(testing::TestData("reference/letter_a.jpg"));
  ASSERT_TRUE(jpeg.ok()) << jpeg.problems.ToString();
  EXPECT_EQ(jpeg.value->width, 240);
  EXPECT_EQ(jpeg.value->height, 320);
  const Image small = Downscaled(*jpeg.value, 80);
  EXPECT_EQ(small.width, 60);
  EXPECT_EQ(small.height, 80);
  EXPECT_EQ(Downscaled(*jpeg.value, 400).rgba, jpeg.value->rgba);
  // A box of four pixels averages them.
  Image four(2, 2, 0x000000ff);
  four.Pixel(1, 1)[0] = 200;
  EXPECT_EQ(Downscaled(four, 1).Pixel(0, 0)[0], 50);
}

TEST(ImageTest, CompareCountsPixelsOverTheTolerance) {
  Image a(10, 10, 0x808080ff), b = a;
  b.Pixel(1, 1)[1] += 5;
  b.Pixel(2, 2)[2] += 40;
  const ImageDifference d = CompareImages(a, b, 8);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.differing_pixels, 1);
  EXPECT_EQ(d.max_channel_difference, 40);
  EXPECT_FALSE(CompareImages(a, Image(10, 9), 8).same_size);
}

TEST(ImageTest, BlitClipsAtTheEdges) {
  Image dst(4, 4, 0x000000ff);
  const Image src(3, 3, 0xffffffff);
  Blit(src, 2, 2, &dst);
  EXPECT_EQ(dst.Pixel(3, 3)[0], 255);
  EXPECT_EQ(dst.Pixel(1, 1)[0], 0);
  EXPECT_NEAR(NonBackgroundFraction(dst, 10), 4.0 / 16, 1e-9);
}

TEST(TextRasterTest, DrawsUnicodeText) {
  TextRasterizer font;
  const std::string path = FindDefaultFont("");
  ASSERT_FALSE(path.empty()) << "install fonts-dejavu-core";
  const Problems loaded = font.Load(path);
  ASSERT_FALSE(loaded.HasErrors()) << loaded.ToString();
  Image image(200, 40, 0xffffffff);
  font.Draw("Šč Ж", 2, 2, 30, 0x000000ff, &image);
  EXPECT_GT(NonBackgroundFraction(image, 30), 0.05);
  EXPECT_GT(font.Measure("Šč Ж", 30), 40);
  const Problems missing = font.Load("/nonexistent.ttf");
  ASSERT_TRUE(missing.HasErrors());
  EXPECT_EQ(missing.begin()->path, "/nonexistent.ttf");  // Says which file.
  testing::TempDir dir;
  testing::WriteAll(dir.File("font.ttf"), "not a font");
  const Problems not_a_font = font.Load(dir.File("font.ttf"));
  ASSERT_TRUE(not_a_font.HasErrors());
  EXPECT_EQ(not_a_font.begin()->ToString(), dir.File("font.ttf") + ": error: not a TrueType font");
  // A font cut short: its table directory points past the end.
  testing::WriteAll(dir.File("cut.ttf"), testing::ReadAll(path).substr(0, 2000));
  EXPECT_TRUE(font.Load(dir.File("cut.ttf")).HasErrors());
}

TEST(GifWriterTest, WritesALoopingAnimation) {
  testing::TempDir dir;
  const std::string path = dir.File("a.gif");
  GifWriter gif;
  ASSERT_FALSE(gif.Open(path, 16, 12, 4).HasErrors());
  for (int f = 0; f < 3; ++f) {
    Image frame(16, 12, 0x336699ff);
    frame.Pixel(f, f)[0] = 255;
    ASSERT_FALSE(gif.AddFrame(frame).HasErrors());
  }
  EXPECT_TRUE(gif.AddFrame(Image(8, 8)).HasErrors());  // Wrong size.
  ASSERT_FALSE(gif.Finish().HasErrors());
  int error = 0;
  GifFileType* in = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(in, nullptr);
  ASSERT_EQ(DGifSlurp(in), GIF_OK);
  EXPECT_EQ(in->SWidth, 16);
  EXPECT_EQ(in->SHeight, 12);
  EXPECT_EQ(in->ImageCount, 3);
  GraphicsControlBlock gcb;
  ASSERT_EQ(DGifSavedExtensionToGCB(in, 1, &gcb), GIF_OK);
  EXPECT_EQ(gcb.DelayTime, 4);
  DGifCloseFile(in, &error);
}

TEST(GifWriterTest, AnUnfinishedGifLeavesNoFile) {
  testing::TempDir dir;
  {
    GifWriter gif;
    ASSERT_FALSE(gif.Open(dir.File("b.gif"), 8, 8, 4).HasErrors());
    ASSERT_FALSE(gif.AddFrame(Image(8, 8)).HasErrors());
  }
  EXPECT_FALSE(ReadPng(dir.File("b.gif")).problems.empty());
  EXPECT_TRUE(testing::ReadAll(dir.File("b.gif")).empty());
}

}  // namespace
}  // namespace dactyl::gl
