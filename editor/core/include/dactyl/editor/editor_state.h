// SPDX-License-Identifier: MIT
// What the editor shows and where, apart from the document: the selected
// letter and phase, the playhead. Undo never touches it.
#ifndef DACTYL_EDITOR_EDITOR_STATE_H_
#define DACTYL_EDITOR_EDITOR_STATE_H_

#include "dactyl/editor/document.h"

namespace dactyl::editor {

struct EditorState {
  LetterId letter = -1;   // Selected letter, or -1.
  int phase = 0;          // Selected phase of that letter.
  bool playing = false;   // Playing the letter's gesture in the viewport.
  bool loop = true;
  float time = 0;         // Playhead in the letter's timeline, seconds.
  float speed = 1;        // Playback speed factor.
  int hovered_dof = -1;   // A slider under the mouse: its segment is tinted.
  bool skeleton = false;  // Bones and joint axes over the hand.
  bool ghosts = false;    // The previous and next phase, see-through.

  // Keeps the selection valid after the document changed (a letter deleted
  // by undo, a phase removed): falls back to the first letter and the last
  // valid phase.
  void Clamp(const Document& doc);
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_EDITOR_STATE_H_
