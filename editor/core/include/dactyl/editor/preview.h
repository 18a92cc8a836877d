// SPDX-License-Identifier: MIT
// Preview: what the viewport plays, apart from any window. Three things
// can play: the selected letter's gesture spelled alone, the transition of
// the release table's chosen cell (its two letters, the release skipped or
// played), and the word preview (the same speller and release decisions as
// dactyl-play). Each is spelled again only when what it comes from changed.
// Knows nothing of ImGui.
#ifndef DACTYL_EDITOR_PREVIEW_H_
#define DACTYL_EDITOR_PREVIEW_H_

#include <string>

#include "dactyl/app/player_state.h"
#include "dactyl/editor/document.h"
#include "dactyl/editor/editor_state.h"
#include "dactyl/motion/timeline.h"

namespace dactyl::editor {

class Preview {
 public:
  // `alphabet` is the document's, and outlives the preview (the word
  // preview spells from it).
  explicit Preview(const Alphabet& alphabet) : word_(alphabet) {}

  // A new document is open: everything is spelled again.
  void Reset();
  // One frame of `dt` seconds. Respells what `doc` changed (`changes`
  // counts its edits, Session::changes()) and moves the playheads: the
  // letter's while it plays in the viewport, the word's while its tab is
  // open (with a 0.8 s rest at the end of a looped word), the transition's
  // while the release tab is open (looped with a 0.5 s rest).
  void Advance(const Document& doc, EditorState& state, long changes, float dt);

  // What the viewport plays now: the release workspace shows the letter
  // until a cell is chosen.
  Workspace Shown(const EditorState& state) const;
  // The pose the viewport shows now (the selected phase of a letter that
  // does not play); returns Shown(state).
  Workspace SamplePose(const Document& doc, const EditorState& state, Phase* pose) const;
  // A line saying what plays: "Letter A, phase 2 (hold)", "Letter A,
  // playing, 0.40 s", "Transition N -> A, release skipped, 0.47 s", "Word
  // preview: "hello", 1.20 s", or "No letter".
  std::string Caption(const Document& doc, const EditorState& state) const;

  // The selected letter's gesture spelled alone.
  const Timeline& letter_timeline() const { return letter_timeline_; }
  // The release-table cell's transition: its two letters spelled with the
  // release skipped or played (EditorState::preview_kind).
  const Timeline& transition_timeline() const { return transition_timeline_; }
  // The stretch of it the viewport plays, seconds: from the first letter's
  // hold to the second's, EditorState::transition_time running from 0 to
  // this.
  float transition_span() const { return transition_span_; }
  // The word preview.
  app::PlayerState& word() { return word_; }
  const app::PlayerState& word() const { return word_; }

 private:
  // What transition_timeline_ was spelled from.
  struct TransitionKey {
    LetterId from = -1, to = -1;
    TransitionKind kind = TransitionKind::kDirect;
    PartialRelease partial;
    long changes = -1;
    bool operator==(const TransitionKey& o) const {
      return from == o.from && to == o.to && kind == o.kind && partial == o.partial &&
             changes == o.changes;
    }
  };
  void SpellTransition(const Document& doc, EditorState& state, const TransitionKey& key);

  Timeline letter_timeline_;
  LetterId timeline_letter_ = -1;  // What letter_timeline_ was spelled from,
  long timeline_changes_ = -1;     // and when.
  Timeline transition_timeline_;
  float transition_start_ = 0, transition_span_ = 0;
  TransitionKey transition_key_;
  app::PlayerState word_;
  long word_changes_ = -1;
  float word_end_wait_ = 0;  // Pause at the end of a looped word.
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_PREVIEW_H_
