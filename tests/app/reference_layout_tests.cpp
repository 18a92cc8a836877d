// SPDX-License-Identifier: MIT
#include "dactyl/app/reference_layout.h"

#include <gtest/gtest.h>

namespace dactyl::app {
namespace {

const PixelRect kViewport{100, 20, 600, 400};

TEST(ReferenceLayoutTest, BehindFitsTheImageWholeIntoTheViewportKeepingItsAspect) {
  const ReferenceLayout l = LayOutReference(kViewport, ReferenceImage{"a.png"}, 300, 400);
  EXPECT_FLOAT_EQ(l.hand.w, 600);
  EXPECT_FLOAT_EQ(l.image.h, 400);  // Taller than wide: the height fills.
  EXPECT_FLOAT_EQ(l.image.w, 300);
  EXPECT_FLOAT_EQ(l.image.x, 100 + 150);
  EXPECT_FLOAT_EQ(l.image.y, 20);
}

TEST(ReferenceLayoutTest, BesidePutsTheHandLeftAndTheImageRight) {
  ReferenceImage r{"a.png"};
  r.placement = ReferencePlacement::kBeside;
  const ReferenceLayout l = LayOutReference(kViewport, r, 800, 400);
  EXPECT_FLOAT_EQ(l.hand.x, 100);
  EXPECT_FLOAT_EQ(l.hand.w, 300);
  EXPECT_FLOAT_EQ(l.area.x, 400);
  EXPECT_FLOAT_EQ(l.area.w, 300);
  EXPECT_FLOAT_EQ(l.image.w, 300);  // Wider than its area: the width fills.
  EXPECT_FLOAT_EQ(l.image.h, 150);
  EXPECT_FLOAT_EQ(l.image.y, 20 + 125);
}

TEST(ReferenceLayoutTest, ScaleAndOffsetMoveTheImageFromTheAreasCentre) {
  ReferenceImage r{"a.png"};
  r.scale = 0.5f;
  r.offset_x = 0.25f;  // A quarter of the width to the right,
  r.offset_y = 0.5f;   // half the height up.
  const ReferenceLayout l = LayOutReference(kViewport, r, 400, 400);
  EXPECT_FLOAT_EQ(l.image.w, 200);
  EXPECT_FLOAT_EQ(l.image.x + l.image.w / 2, 400 + 150);
  EXPECT_FLOAT_EQ(l.image.y + l.image.h / 2, 220 - 200);
}

}  // namespace
}  // namespace dactyl::app
