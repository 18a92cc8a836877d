// SPDX-License-Identifier: MIT
// The reference images an editor shows, decoded (PNG or JPEG, stb_image)
// and uploaded as textures when first shown, kept for the next frames and
// read again when the file changes on disk. A few are kept at once (the
// ones shown last); each is shrunk to kMaxReferenceSide first, more than a
// viewport needs. Needs the window's GL context.
#ifndef DACTYL_APP_REFERENCE_IMAGE_CACHE_H_
#define DACTYL_APP_REFERENCE_IMAGE_CACHE_H_

#include <memory>
#include <string>
#include <vector>

#include "dactyl/gl/image_quad.h"
#include "dactyl/problem.h"

namespace dactyl::app {

inline constexpr int kMaxReferenceSide = 2048;

class ReferenceImageCache {
 public:
  // The image at `path` (a file's path as the process opens it), ready to
  // draw; nullptr when it cannot be decoded or uploaded (Problems() says
  // why).
  const gl::ImageQuad* Get(const std::string& path);
  // The image at `path` as last decoded, without reading anything; nullptr
  // when it was not (or could not be).
  const gl::ImageQuad* Find(const std::string& path) const;
  // Why images asked for could not be shown, one problem a path (the
  // latest try of each).
  Problems problems() const;
  // Rises whenever problems() changed.
  int generation() const { return generation_; }

 private:
  struct Entry {
    std::string path;
    long long mtime_ns = 0, size = -1;  // Of the file decoded.
    std::unique_ptr<gl::ImageQuad> quad;
    std::vector<Problem> problems;
    long long used = 0;
  };
  std::vector<Entry> entries_;
  long long clock_ = 0;
  int generation_ = 0;
};

}  // namespace dactyl::app

#endif  // DACTYL_APP_REFERENCE_IMAGE_CACHE_H_
