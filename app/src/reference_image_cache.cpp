// SPDX-License-Identifier: MIT
#include "dactyl/app/reference_image_cache.h"

#include <algorithm>

#include "dactyl/io/platform.h"

namespace dactyl::app {
namespace {

// Textures kept at once: a few letters' photos, 16 MB each at most.
constexpr size_t kKeptImages = 6;

}  // namespace

const gl::ImageQuad* ReferenceImageCache::Get(const std::string& path) {
  const PathInfo info = StatPath(path);
  const long long mtime = info.exists ? info.mtime_ns : 0;
  const long long size = info.exists ? static_cast<long long>(info.size) : -1;
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const Entry& e) { return e.path == path; });
  if (it != entries_.end() && it->mtime_ns == mtime && it->size == size) {
    it->used = ++clock_;
    return it->quad.get();
  }
  if (it == entries_.end()) {
    if (entries_.size() >= kKeptImages) {
      entries_.erase(
          std::min_element(entries_.begin(), entries_.end(),
                           [](const Entry& a, const Entry& b) { return a.used < b.used; }));
    }
    entries_.push_back(Entry{});
    it = entries_.end() - 1;
    it->path = path;
  }
  const bool had_problems = !it->problems.empty();
  it->mtime_ns = mtime;
  it->size = size;
  it->used = ++clock_;
  it->quad.reset();
  it->problems.clear();
  Result<gl::Image> image = gl::ReadImage(path);
  Problems problems = image.problems;
  if (image.value) {
    auto quad = std::make_unique<gl::ImageQuad>();
    Problems uploaded = quad->Upload(gl::Downscaled(*image.value, kMaxReferenceSide));
    for (const Problem& p : uploaded) problems.AddError(path, 0, p.message);
    if (!uploaded.HasErrors()) it->quad = std::move(quad);
  }
  for (const Problem& p : problems) it->problems.push_back(p);
  if (had_problems || !it->problems.empty()) ++generation_;
  return it->quad.get();
}

const gl::ImageQuad* ReferenceImageCache::Find(const std::string& path) const {
  for (const Entry& e : entries_) {
    if (e.path == path) return e.quad.get();
  }
  return nullptr;
}

Problems ReferenceImageCache::problems() const {
  Problems all;
  for (const Entry& e : entries_) {
    for (const Problem& p : e.problems) all.Add(p);
  }
  return all;
}

}  // namespace dactyl::app
