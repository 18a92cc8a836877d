// SPDX-License-Identifier: MIT
// Where a reference image goes in a viewport: behind the hand, fitted
// whole into the viewport; or beside it, the hand in the viewport's left
// half and the image fitted into the right half. Either way its aspect is
// kept, then scaled and moved by the reference's scale and offset. Plain
// arithmetic in window pixels (top-left origin), no GL.
#ifndef DACTYL_APP_REFERENCE_LAYOUT_H_
#define DACTYL_APP_REFERENCE_LAYOUT_H_

#include "dactyl/io/reference_images_io.h"

namespace dactyl::app {

struct PixelRect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct ReferenceLayout {
  PixelRect hand;   // Where the hand is drawn (and picked).
  PixelRect area;   // Where the image may show (it is clipped to it).
  PixelRect image;  // The whole image, scaled and moved; may reach past the area.
};

// The layout of `reference`, an image of `image_width` x `image_height`
// pixels, in `viewport`. An image of no size gets an empty image rectangle
// (the hand keeps its place).
ReferenceLayout LayOutReference(const PixelRect& viewport, const ReferenceImage& reference,
                                int image_width, int image_height);

}  // namespace dactyl::app

#endif  // DACTYL_APP_REFERENCE_LAYOUT_H_
