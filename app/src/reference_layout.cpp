// SPDX-License-Identifier: MIT
#include "dactyl/app/reference_layout.h"

#include <algorithm>

namespace dactyl::app {

ReferenceLayout LayOutReference(const PixelRect& viewport, const ReferenceImage& reference,
                                int image_width, int image_height) {
  ReferenceLayout layout;
  layout.hand = layout.area = viewport;
  if (reference.placement == ReferencePlacement::kBeside) {
    layout.hand.w = viewport.w / 2;
    layout.area.x = viewport.x + layout.hand.w;
    layout.area.w = viewport.w - layout.hand.w;
  }
  if (image_width <= 0 || image_height <= 0) {
    layout.image = {layout.area.x + layout.area.w / 2, layout.area.y + layout.area.h / 2, 0, 0};
    return layout;
  }
  ReferenceImage r = reference;
  r.Clamp();
  const PixelRect& a = layout.area;
  const float fit = std::min(a.w / image_width, a.h / image_height) * r.scale;
  const float w = image_width * fit, h = image_height * fit;
  // The offset's y is up; the window's, down.
  const float cx = a.x + a.w / 2 + r.offset_x * a.w;
  const float cy = a.y + a.h / 2 - r.offset_y * a.h;
  layout.image = {cx - w / 2, cy - h / 2, w, h};
  return layout;
}

}  // namespace dactyl::app
