// SPDX-License-Identifier: MIT
#include "dactyl/app/silhouettes.h"

#include "dactyl/app/pose_renderer.h"

namespace dactyl::app {
namespace {

// The hand's pixels: the skin is warm (red well above blue), the
// background's gradient grey-blue.
std::vector<bool> Mask(const gl::Image& image) {
  std::vector<bool> mask(static_cast<size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.Pixel(x, y);
      mask[static_cast<size_t>(y) * image.width + x] = p[0] > p[2] + 24;
    }
  }
  return mask;
}

}  // namespace

Problems MeasureSilhouetteOverlap(const Alphabet& alphabet, const HandModel& model,
                                  const HandMeshes& meshes, int size,
                                  std::vector<LetterLikeness>* pairs) {
  HeadlessPoseRenderer renderer;
  Problems problems = renderer.Create(model, meshes.segments, meshes.skin_or_null(), size, size);
  if (problems.HasErrors()) return problems;
  const gl::Camera camera;  // The viewer's view, the same for every letter.
  gl::RenderOptions options;
  options.mirror = alphabet.handedness == Handedness::kLeft;
  std::vector<std::vector<bool>> masks(alphabet.letters.size());
  for (size_t i = 0; i < alphabet.letters.size(); ++i) {
    if (!alphabet.letters[i].loaded) continue;
    masks[i] = Mask(renderer.Render(alphabet.letters[i].gesture.Hold(), camera, options));
  }
  for (LetterLikeness& l : *pairs) {
    const std::vector<bool>& a = masks[l.a];
    const std::vector<bool>& b = masks[l.b];
    if (a.empty() || b.empty()) continue;
    long both = 0, either = 0;
    for (size_t k = 0; k < a.size(); ++k) {
      both += a[k] && b[k];
      either += a[k] || b[k];
    }
    l.overlap = either > 0 ? static_cast<float>(both) / either : 0.f;
  }
  return problems;
}

}  // namespace dactyl::app
