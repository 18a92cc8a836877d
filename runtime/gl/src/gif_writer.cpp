// SPDX-License-Identifier: MIT
#include "dactyl/gl/gif_writer.h"

#include <gif_lib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "dactyl/io/platform.h"

namespace dactyl::gl {
namespace {

constexpr int kPaletteSize = 256;

// 5 bits a channel -> palette index, filled lazily.
constexpr int kLookupSize = 32 * 32 * 32;

}  // namespace

struct GifWriter::State {
  std::string path;
  std::string temp_path;
  GifFileType* gif = nullptr;
  int width = 0, height = 0, delay_cs = 4;
  bool has_palette = false;
  GifColorType palette[kPaletteSize];
  std::vector<int16_t> lookup = std::vector<int16_t>(kLookupSize, -1);
  std::vector<GifByteType> line;

  Problems Error(const std::string& what, int code) const {
    Problems p;
    // giflib's "Write failed (disk full?)" guesses; the system's error says.
    const bool write = code == E_GIF_ERR_WRITE_FAILED || code == E_GIF_ERR_DISK_IS_FULL;
    const char* why = write && errno != 0 ? std::strerror(errno) : GifErrorString(code);
    p.AddError(path, 0, what + ": " + why);
    return p;
  }

  int Nearest(const uint8_t* rgb) {
    const int key = (rgb[0] >> 3) << 10 | (rgb[1] >> 3) << 5 | (rgb[2] >> 3);
    if (lookup[key] >= 0) return lookup[key];
    int best = 0, best_distance = 1 << 30;
    for (int i = 0; i < kPaletteSize; ++i) {
      const int dr = palette[i].Red - rgb[0], dg = palette[i].Green - rgb[1],
                db = palette[i].Blue - rgb[2];
      const int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
      if (d < best_distance) {
        best_distance = d;
        best = i;
      }
    }
    lookup[key] = static_cast<int16_t>(best);
    return best;
  }
};

GifWriter::GifWriter() = default;

GifWriter::~GifWriter() {
  if (state_ && state_->gif != nullptr) {
    int error = 0;
    EGifCloseFile(state_->gif, &error);
    RemoveFile(state_->temp_path);
  }
}

Problems GifWriter::Open(const std::string& path, int width, int height, int delay_cs) {
  state_ = std::make_unique<State>();
  state_->path = path;
  state_->width = width;
  state_->height = height;
  state_->delay_cs = delay_cs;
  const int fd = CreateTempFileBeside(path, &state_->temp_path);
  if (fd < 0) {
    Problems p;
    p.AddError(path, 0, std::string("cannot write: ") + std::strerror(errno));
    return p;
  }
  int error = 0;
  state_->gif = EGifOpenFileHandle(fd, &error);
  if (state_->gif == nullptr) {
    RemoveFile(state_->temp_path);
    return state_->Error("cannot start the GIF", error);
  }
  EGifSetGifVersion(state_->gif, true);
  state_->line.resize(width);
  return {};
}

Problems GifWriter::AddFrame(const Image& frame) {
  State& s = *state_;
  if (s.gif == nullptr) {
    Problems p;
    p.AddError(s.path, 0, "the GIF is not open");
    return p;
  }
  if (frame.width != s.width || frame.height != s.height) {
    Problems p;
    p.AddError(s.path, 0, "frame size differs from the GIF's");
    return p;
  }
  if (!s.has_palette) {
    // Median-cut palette of the first frame.
    const size_t n = size_t(s.width) * s.height;
    std::vector<GifByteType> r(n), g(n), b(n), out(n);
    for (size_t i = 0; i < n; ++i) {
      r[i] = frame.rgba[i * 4];
      g[i] = frame.rgba[i * 4 + 1];
      b[i] = frame.rgba[i * 4 + 2];
    }
    int size = kPaletteSize;
    std::memset(s.palette, 0, sizeof s.palette);
    if (GifQuantizeBuffer(s.width, s.height, &size, r.data(), g.data(), b.data(), out.data(),
                          s.palette) == GIF_ERROR) {
      Problems p;
      p.AddError(s.path, 0, "cannot build the GIF's palette");
      return p;
    }
    ColorMapObject* map = GifMakeMapObject(kPaletteSize, s.palette);
    if (EGifPutScreenDesc(s.gif, s.width, s.height, 8, 0, map) == GIF_ERROR) {
      GifFreeMapObject(map);
      return s.Error("cannot write the GIF header", s.gif->Error);
    }
    GifFreeMapObject(map);
    // NETSCAPE2.0: loop forever.
    const GifByteType loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(s.gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(s.gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(s.gif, 3, loop) == GIF_ERROR ||
        EGifPutExtensionTrailer(s.gif) == GIF_ERROR) {
      return s.Error("cannot write the GIF loop block", s.gif->Error);
    }
    s.has_palette = true;
  }
  GraphicsControlBlock gcb;
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = s.delay_cs;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  const size_t length = EGifGCBToExtension(&gcb, extension);
  if (EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, int(length), extension) == GIF_ERROR ||
      EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, nullptr) == GIF_ERROR) {
    return s.Error("cannot write a GIF frame", s.gif->Error);
  }
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      s.line[x] = static_cast<GifByteType>(s.Nearest(frame.Pixel(x, y)));
    }
    if (EGifPutLine(s.gif, s.line.data(), s.width) == GIF_ERROR) {
      return s.Error("cannot write a GIF frame", s.gif->Error);
    }
  }
  return {};
}

Problems GifWriter::Finish() {
  State& s = *state_;
  int error = 0;
  const int result = EGifCloseFile(s.gif, &error);
  s.gif = nullptr;
  if (result == GIF_ERROR) {
    RemoveFile(s.temp_path);
    return s.Error("cannot finish the GIF", error);
  }
  if (!RenameReplacing(s.temp_path, s.path)) {
    Problems p;
    p.AddError(s.path, 0, std::string("cannot replace: ") + std::strerror(errno));
    RemoveFile(s.temp_path);
    return p;
  }
  return {};
}

}  // namespace dactyl::gl
