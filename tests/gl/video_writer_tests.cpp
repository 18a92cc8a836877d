// SPDX-License-Identifier: MIT
// The video writer: what it refuses, that a video decodes back to its
// frames (read with FFmpeg's own demuxer and decoder), and that nothing is
// left under the name when it is not finished.
#include "dactyl/gl/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace dactyl::gl {
namespace {

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string TempDir() {
  char name[] = "/tmp/dactyl_video_XXXXXX";
  return mkdtemp(name);
}

int FilesIn(const std::string& dir) {
  const std::string command = "test $(ls -A '" + dir + "' | wc -l) -eq 0";
  return std::system(command.c_str()) == 0 ? 0 : 1;
}

struct Decoded {
  std::string codec;
  int width = 0, height = 0, frames = 0;
  std::vector<int> lumas;  // The centre pixel's Y of each frame.
};

Decoded Decode(const std::string& path) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(format, nullptr);
  const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (stream >= 0) {
    const AVCodecParameters* par = format->streams[stream]->codecpar;
    const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
    AVCodecContext* codec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(codec, par);
    avcodec_open2(codec, decoder, nullptr);
    d.codec = avcodec_get_name(par->codec_id);
    d.width = par->width;
    d.height = par->height;
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    auto drain = [&] {
      while (avcodec_receive_frame(codec, frame) == 0) {
        ++d.frames;
        d.lumas.push_back(
            frame->data[0][frame->linesize[0] * (frame->height / 2) + frame->width / 2]);
      }
    };
    while (av_read_frame(format, packet) >= 0) {
      if (packet->stream_index == stream) {
        avcodec_send_packet(codec, packet);
        drain();
      }
      av_packet_unref(packet);
    }
    avcodec_send_packet(codec, nullptr);
    drain();
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
  }
  avformat_close_input(&format);
  return d;
}

// Frame i is grey at 20 + 20 i.
Image Grey(int width, int height, int i) {
  const uint32_t v = 20 + 20 * i;
  return Image(width, height, v << 24 | v << 16 | v << 8 | 0xff);
}

TEST(VideoWriterTest, TheNameSaysTheCodec) {
  EXPECT_EQ(VideoCodecFor("a.mp4"), VideoCodec::kH264);
  EXPECT_EQ(VideoCodecFor("dir/A.MP4"), VideoCodec::kH264);
  EXPECT_EQ(VideoCodecFor("a.webm"), VideoCodec::kVp9);
  EXPECT_FALSE(VideoCodecFor("a.avi"));
  EXPECT_FALSE(VideoCodecFor("mp4"));
  EXPECT_FALSE(VideoCodecFor("a.mp4.part"));
}

TEST(VideoWriterTest, RefusesWhatItCannotWrite) {
  const std::string dir = TempDir();
  VideoWriter v;
  EXPECT_TRUE(v.Open(dir + "/a.avi", 64, 64, 25).HasErrors());
  EXPECT_TRUE(v.Open(dir + "/a.mp4", 65, 64, 25).HasErrors());
  EXPECT_TRUE(v.Open(dir + "/a.mp4", 8, 8, 25).HasErrors());
  EXPECT_TRUE(v.Open(dir + "/a.mp4", 64, 64, 0).HasErrors());
  const Problems missing = v.Open(dir + "/no/such/a.mp4", 64, 64, 25);
  ASSERT_TRUE(missing.HasErrors());
  EXPECT_EQ(missing[0].path, dir + "/no/such/a.mp4");
  EXPECT_EQ(FilesIn(dir), 0);
  // A frame of another size.
  ASSERT_FALSE(v.Open(dir + "/a.mp4", 64, 64, 25).HasErrors());
  EXPECT_TRUE(v.AddFrame(Image(32, 32)).HasErrors());
  rmdir(dir.c_str());
}

TEST(VideoWriterTest, DecodesBackToItsFrames) {
  const std::string dir = TempDir();
  for (const char* name : {"/grey.mp4", "/grey.webm"}) {
    const std::string path = dir + name;
    {
      VideoWriter v;
      ASSERT_FALSE(v.Open(path, 96, 64, 25).HasErrors());
      for (int i = 0; i < 10; ++i) ASSERT_FALSE(v.AddFrame(Grey(96, 64, i)).HasErrors());
      EXPECT_EQ(v.frames(), 10);
      EXPECT_FALSE(Exists(path)) << "only at Finish";
      ASSERT_FALSE(v.Finish().HasErrors());
    }
    const Decoded d = Decode(path);
    EXPECT_EQ(d.codec, std::string(name).find("mp4") != std::string::npos ? "h264" : "vp9");
    EXPECT_EQ(d.width, 96);
    EXPECT_EQ(d.height, 64);
    ASSERT_EQ(d.frames, 10) << path;
    for (int i = 0; i < 10; ++i) {
      // Limited-range BT.601: Y = 16 + 219 * v / 255.
      const int expected = 16 + (219 * (20 + 20 * i) + 127) / 255;
      EXPECT_NEAR(d.lumas[i], expected, 3) << path << " frame " << i;
    }
    unlink(path.c_str());
  }
  EXPECT_EQ(FilesIn(dir), 0);
  rmdir(dir.c_str());
}

TEST(VideoWriterTest, AnUnfinishedVideoLeavesNothing) {
  const std::string dir = TempDir();
  {
    VideoWriter v;
    ASSERT_FALSE(v.Open(dir + "/a.webm", 64, 64, 25).HasErrors());
    ASSERT_FALSE(v.AddFrame(Grey(64, 64, 1)).HasErrors());
    EXPECT_EQ(FilesIn(dir), 1);  // The temporary file.
  }
  EXPECT_EQ(FilesIn(dir), 0);
  rmdir(dir.c_str());
}

}  // namespace
}  // namespace dactyl::gl
