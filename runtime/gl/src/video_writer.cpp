// SPDX-License-Identifier: MIT
#include "dactyl/gl/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace dactyl::gl {
namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoWriter::State {
  std::string path, temp_path;
  int width = 0, height = 0, frames = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;
  bool header_written = false;

  ~State() {
    sws_freeContext(scale);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!temp_path.empty()) unlink(temp_path.c_str());
  }

  Problems Error(const std::string& what, int code = 0) const {
    Problems p;
    p.AddError(path, 0, code == 0 ? what : what + ": " + AvError(code));
    return p;
  }

  // Sends `f` (nullptr: the end) to the encoder and writes what comes out.
  Problems Encode(const AVFrame* f) {
    int result = avcodec_send_frame(codec, f);
    if (result < 0) return Error("cannot encode a frame", result);
    for (;;) {
      result = avcodec_receive_packet(codec, packet);
      if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return {};
      if (result < 0) return Error("cannot encode a frame", result);
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      result = av_interleaved_write_frame(format, packet);  // Takes the packet's data.
      if (result < 0) return Error("cannot write", result);
      if (format->pb->error < 0) return Error("cannot write", format->pb->error);
    }
  }
};

VideoWriter::VideoWriter() = default;
VideoWriter::~VideoWriter() = default;

int VideoWriter::frames() const { return state_ ? state_->frames : 0; }

Problems VideoWriter::Open(const std::string& path, int width, int height, int fps) {
  // FFmpeg's own chatter (the encoder's settings and statistics) stays
  // off the terminal; what fails is reported through Problems.
  av_log_set_level(AV_LOG_ERROR);
  state_ = std::make_unique<State>();
  State& s = *state_;
  s.path = path;
  s.width = width;
  s.height = height;
  const std::optional<VideoCodec> codec = VideoCodecFor(path);
  if (!codec) return s.Error("a video file's name must end in .mp4 (H.264) or .webm (VP9)");
  if (width < 16 || height < 16 || width > 8192 || height > 8192 || width % 2 != 0 ||
      height % 2 != 0) {
    return s.Error("a video's width and height must be even numbers from 16 to 8192 (not " +
                   std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  if (fps < 1 || fps > 120) return s.Error("a video's frame rate must be 1 to 120 a second");
  const bool h264 = *codec == VideoCodec::kH264;
  const char* encoder_name = h264 ? "libx264" : "libvpx-vp9";
  const AVCodec* encoder = avcodec_find_encoder_by_name(encoder_name);
  if (encoder == nullptr) {
    return s.Error(std::string("this FFmpeg has no ") + encoder_name + " encoder for " +
                   VideoCodecName(*codec));
  }

  std::string pattern = path + ".tmp.XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) return s.Error(std::string("cannot write: ") + std::strerror(errno));
  s.temp_path = name.data();
  fchmod(fd, 0644);
  close(fd);

  int result = avformat_alloc_output_context2(&s.format, nullptr, h264 ? "mp4" : "webm",
                                              s.temp_path.c_str());
  if (result < 0) return s.Error("cannot start the video", result);
  s.codec = avcodec_alloc_context3(encoder);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (s.codec == nullptr || s.frame == nullptr || s.packet == nullptr) {
    return s.Error("out of memory starting the video");
  }
  s.codec->width = width;
  s.codec->height = height;
  s.codec->time_base = AVRational{1, fps};
  s.codec->framerate = AVRational{fps, 1};
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->gop_size = 2 * fps;  // A key frame every 2 s: seeking in a player stays quick.
  s.codec->colorspace = AVCOL_SPC_SMPTE170M;
  s.codec->color_primaries = AVCOL_PRI_SMPTE170M;
  s.codec->color_trc = AVCOL_TRC_SMPTE170M;
  s.codec->color_range = AVCOL_RANGE_MPEG;
  s.codec->thread_count = 0;  // As many as the machine has.
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) {
    s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* options = nullptr;
  if (h264) {
    // A flat background and smooth shading: crf 18 is visually lossless.
    av_dict_set(&options, "preset", "fast", 0);
    av_dict_set(&options, "crf", "18", 0);
  } else {
    av_dict_set(&options, "crf", "24", 0);
    av_dict_set(&options, "b", "0", 0);  // Constant quality.
    av_dict_set(&options, "deadline", "good", 0);
    av_dict_set(&options, "cpu-used", "5", 0);
    av_dict_set(&options, "row-mt", "1", 0);
  }
  result = avcodec_open2(s.codec, encoder, &options);
  av_dict_free(&options);
  if (result < 0)
    return s.Error(std::string("cannot start the ") + encoder_name + " encoder", result);

  s.stream = avformat_new_stream(s.format, nullptr);
  if (s.stream == nullptr) return s.Error("out of memory starting the video");
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = s.codec->framerate;
  result = avcodec_parameters_from_context(s.stream->codecpar, s.codec);
  if (result < 0) return s.Error("cannot start the video", result);

  result = avio_open(&s.format->pb, s.temp_path.c_str(), AVIO_FLAG_WRITE);
  if (result < 0) return s.Error("cannot write", result);
  AVDictionary* muxer = nullptr;
  if (h264) av_dict_set(&muxer, "movflags", "+faststart", 0);
  result = avformat_write_header(s.format, &muxer);
  av_dict_free(&muxer);
  if (result < 0) return s.Error("cannot write the video's header", result);
  s.header_written = true;

  s.frame->format = s.codec->pix_fmt;
  s.frame->width = width;
  s.frame->height = height;
  result = av_frame_get_buffer(s.frame, 0);
  if (result < 0) return s.Error("out of memory starting the video", result);
  s.scale = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                           SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (s.scale == nullptr) return s.Error("cannot convert the frames' colours");
  // RGBA (full range) to BT.601 limited-range YUV, as tagged above.
  const int* coefficients = sws_getCoefficients(SWS_CS_ITU601);
  sws_setColorspaceDetails(s.scale, coefficients, 1, coefficients, 0, 0, 1 << 16, 1 << 16);
  return {};
}

Problems VideoWriter::AddFrame(const Image& image) {
  if (!state_ || state_->scale == nullptr) {
    Problems p;
    p.AddError(state_ ? state_->path : "", 0, "the video is not open");
    return p;
  }
  State& s = *state_;
  if (image.width != s.width || image.height != s.height) {
    return s.Error("frame size differs from the video's");
  }
  int result = av_frame_make_writable(s.frame);
  if (result < 0) return s.Error("out of memory", result);
  const uint8_t* source[1] = {image.rgba.data()};
  const int stride[1] = {4 * image.width};
  sws_scale(s.scale, source, stride, 0, image.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames;
  Problems p = s.Encode(s.frame);
  if (!p.HasErrors()) ++s.frames;
  return p;
}

Problems VideoWriter::Finish() {
  if (!state_ || !state_->header_written) {
    Problems p;
    p.AddError(state_ ? state_->path : "", 0, "the video is not open");
    return p;
  }
  State& s = *state_;
  Problems p = s.Encode(nullptr);
  if (p.HasErrors()) return p;
  int result = av_write_trailer(s.format);
  if (result < 0) return s.Error("cannot finish the video", result);
  if (s.format->pb->error < 0) return s.Error("cannot write", s.format->pb->error);
  avio_flush(s.format->pb);
  if (s.format->pb->error < 0) return s.Error("cannot write", s.format->pb->error);
  result = avio_closep(&s.format->pb);
  if (result < 0) return s.Error("cannot write", result);
  // On the disk before it gets the name, as WriteFileAtomic does.
  const int fd = open(s.temp_path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && fsync(fd) == 0;
  if (fd >= 0) close(fd);
  if (!synced) return s.Error(std::string("cannot flush to disk: ") + std::strerror(errno));
  if (std::rename(s.temp_path.c_str(), s.path.c_str()) != 0) {
    return s.Error(std::string("cannot replace: ") + std::strerror(errno));
  }
  s.temp_path.clear();  // Moved into place: nothing for ~State to remove.
  s.header_written = false;
  return {};
}

}  // namespace dactyl::gl
