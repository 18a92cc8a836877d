// SPDX-License-Identifier: MIT
#include "dactyl/editor/editor_state.h"

#include <algorithm>

namespace dactyl::editor {

void EditorState::ShowTabs() {
  if (release_tab && !shown_release_tab) {
    workspace = Workspace::kRelease;
  } else if (word_tab && !shown_word_tab) {
    workspace = Workspace::kWord;
  } else if (workspace == Workspace::kRelease && !release_tab) {
    workspace = word_tab ? Workspace::kWord : Workspace::kLetter;
  } else if (workspace == Workspace::kWord && !word_tab) {
    workspace = release_tab ? Workspace::kRelease : Workspace::kLetter;
  }
  shown_release_tab = release_tab;
  shown_word_tab = word_tab;
}

void EditorState::SelectTouched(const Document& doc, const Command::Touched& touched) {
  if (doc.FindLetter(touched.letter) != nullptr) {
    if (touched.letter != letter) time = 0;
    letter = touched.letter;
    if (touched.phase >= 0) phase = touched.phase;
    ShowLetter();
  }
  Clamp(doc);
}

void EditorState::SelectReleaseCell(const Document& doc, int from, int to,
                                    const ReleaseReview* review) {
  const Alphabet& a = doc.alphabet();
  release_from = doc.IdAt(from);
  release_to = doc.IdAt(to);
  preview_kind = a.release_table.Kind(a.letters[from].name, a.letters[to].name);
  if (review != nullptr && review->MadeFor(a)) {
    preview_partial = review->PartialFor(a, from, to);
  } else if (const PartialRelease* p =
                 a.release_table.Partial(a.letters[from].name, a.letters[to].name)) {
    preview_partial = *p;
  } else {
    preview_partial = kEveryChainToTheRelease;
  }
  transition_playing = true;
}

void EditorState::Clamp(const Document& doc) {
  if (doc.IndexOf(release_from) < 0 || doc.IndexOf(release_to) < 0) {
    release_from = release_to = -1;
  }
  if (doc.letter_count() == 0) {
    letter = -1;
    phase = 0;
    return;
  }
  if (doc.IndexOf(letter) < 0) letter = doc.IdAt(0);
  const int phases = static_cast<int>(doc.FindLetter(letter)->gesture.phases.size());
  phase = std::clamp(phase, 0, std::max(phases - 1, 0));
}

}  // namespace dactyl::editor
