// SPDX-License-Identifier: MIT
// What the editor shows and where, apart from the document: the selected
// letter and phase, the playhead. Undo never touches it.
#ifndef DACTYL_EDITOR_EDITOR_STATE_H_
#define DACTYL_EDITOR_EDITOR_STATE_H_

#include <optional>
#include <string>
#include <vector>

#include "dactyl/editor/command.h"
#include "dactyl/editor/document.h"
#include "dactyl/editor/release_review.h"

namespace dactyl::editor {

// What the viewport shows: the selected letter, the word preview, or the
// transition of the release-table cell.
enum class Workspace { kLetter, kWord, kRelease };

struct EditorState {
  LetterId letter = -1;  // Selected letter, or -1.
  int phase = 0;         // Selected phase of that letter.
  bool playing = false;  // Playing the letter's gesture in the viewport.
  bool loop = true;
  float time = 0;        // Playhead in the letter's timeline, seconds.
  float speed = 1;       // Playback speed factor.
  int hovered_dof = -1;  // A slider under the mouse: its segment is tinted.
  // The part of the hand clicked (or hovered) in the viewport: the DOFs a
  // drag on it moves, whose sliders the Phase panel highlights.
  std::vector<int> part_dofs;
  // The phase Copy phase took (from any letter) and where from ("B 1"):
  // what Paste phase and Paste part put into the selected phase.
  std::optional<Phase> clipboard;
  std::string clipboard_from;
  bool skeleton = false;   // Bones and joint axes over the hand.
  bool ghosts = false;     // The previous and next phase, see-through.
  bool left_hand = false;  // Mirrored: a left hand, in every view and export.
  bool segments = false;   // The rigid segments instead of the skinned hand
                           // (in every view and export).

  // What the viewport plays: the tab the author turned to last, or the
  // letter once a phase is edited or another letter chosen (ShowTabs,
  // ShowLetter).
  Workspace workspace = Workspace::kLetter;
  bool release_tab = false;  // The side panel shows the release table.
  bool word_tab = false;     // The bottom panel shows the word preview.
  bool shown_release_tab = false, shown_word_tab = false;  // Last frame's.
  // The release-table cell: letters from -> to, and how its transition
  // plays in the viewport.
  LetterId release_from = -1, release_to = -1;
  // Which of the three ways the viewport plays (direct, partial, through
  // the release), and the partial release it plays.
  TransitionKind preview_kind = TransitionKind::kDirect;
  PartialRelease preview_partial;
  bool transition_playing = true;
  float transition_time = 0;
  ReleaseFilter release_filter = ReleaseFilter::kAll;
  bool word_loop = true;

  // Keeps the selection valid after the document changed (a letter deleted
  // by undo, a phase removed): falls back to the first letter and the last
  // valid phase.
  void Clamp(const Document& doc);

  // After an undo or redo: selects the letter and phase it changed (when
  // they still exist) and shows them, so the author sees what came back.
  void SelectTouched(const Document& doc, const Command::Touched& touched);

  // Selects the release-table cell letters[from] -> letters[to] and plays
  // it as the table has it; a partial one with the table's partial
  // release, else `review`'s (ReleaseReview::PartialFor), when given one
  // made for these letters.
  void SelectReleaseCell(const Document& doc, int from, int to, const ReleaseReview* review);

  // Once a frame, after both tabbed panels: a tab just opened takes the
  // viewport; closing the tab the viewport plays hands it to the other
  // open one, or to the letter.
  void ShowTabs();
  // A phase was edited or a letter or phase chosen: the viewport shows it,
  // whatever tab is open.
  void ShowLetter() { workspace = Workspace::kLetter; }
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_EDITOR_STATE_H_
