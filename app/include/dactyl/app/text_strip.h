// SPDX-License-Identifier: MIT
// The text being spelled, drawn with ImGui (the player's strip across the
// top of its window, and the editor's word preview):
// the current letter highlighted, letters already spelled dimmed, skipped
// characters struck through. Long texts scroll to keep the current letter
// in view. It tells which letter the pointer is over and which was clicked.
#ifndef DACTYL_APP_TEXT_STRIP_H_
#define DACTYL_APP_TEXT_STRIP_H_

#include <string>

#include "dactyl/motion/speller.h"

namespace dactyl::app {

// The letters (indices into spelled.timeline.letters) under the pointer
// and clicked this frame, or -1.
struct TextStripPointer {
  int hovered = -1;
  int clicked = -1;
};

// Draws into the current ImGui window's draw list at the cursor, `width`
// pixels wide. `current` is the letter index the hand is at (or -1).
TextStripPointer DrawTextStrip(const std::string& text, const SpellResult& spelled, int current,
                               float width);

}  // namespace dactyl::app

#endif  // DACTYL_APP_TEXT_STRIP_H_
