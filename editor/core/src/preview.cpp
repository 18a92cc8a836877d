// SPDX-License-Identifier: MIT
#include "dactyl/editor/preview.h"

#include <algorithm>
#include <cstdio>

#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"

namespace dactyl::editor {

namespace {

// "release skipped", "through the release", "partial: thumb index".
std::string TransitionCaption(const EditorState& state) {
  switch (state.preview_kind) {
    case TransitionKind::kDirect:
      return "release skipped";
    case TransitionKind::kRelease:
      return "through the release";
    case TransitionKind::kPartial:
      break;
  }
  return "partial: " + ChainListText(state.preview_partial.chains);
}

}  // namespace

void Preview::Reset() { timeline_changes_ = -1; }

void Preview::Advance(const Document& doc, EditorState& state, long changes, float dt) {
  // The selected letter, respelled only when the letter or the document
  // changed.
  if (state.letter != timeline_letter_ || changes != timeline_changes_) {
    const int index = doc.IndexOf(state.letter);
    letter_timeline_ = index >= 0 ? SpellLetters({index}, doc.alphabet()).timeline : Timeline{};
    timeline_letter_ = state.letter;
    timeline_changes_ = changes;
  }
  if (state.workspace == Workspace::kLetter && state.playing) {
    state.time += dt * state.speed;
    if (state.time > letter_timeline_.Duration()) {
      state.time = state.loop ? 0 : letter_timeline_.Duration();
      state.playing = state.loop;
    }
  }
  // The word preview follows every edit at once.
  if (changes != word_changes_) {
    word_.Refresh();
    word_changes_ = changes;
  }
  // The word plays while its tab is open, whatever the viewport shows (its
  // strip and clock are in that tab).
  if (state.word_tab) {
    word_.Advance(dt);
    if (word_.finished() && state.word_loop && !word_.paused()) {
      word_end_wait_ += dt;
      if (word_end_wait_ > 0.8f) {
        word_.Restart();
        word_end_wait_ = 0;
      }
    }
  }
  // The release-table cell's transition, looped with a short rest.
  const TransitionKey key{state.release_from, state.release_to, state.preview_kind,
                          state.preview_partial, changes};
  if (!(key == transition_key_)) SpellTransition(doc, state, key);
  if (state.release_tab && state.transition_playing) {
    state.transition_time += dt * state.speed;
    if (state.transition_time > transition_span_ + 0.5f) {
      state.transition_time = 0;
    }
  }
}

void Preview::SpellTransition(const Document& doc, EditorState& state, const TransitionKey& key) {
  const int from = doc.IndexOf(key.from), to = doc.IndexOf(key.to);
  const Alphabet& alphabet = doc.alphabet();
  const bool ok =
      from >= 0 && to >= 0 && alphabet.letters[from].loaded && alphabet.letters[to].loaded;
  // The pair alone, as the chosen kind: exactly what the speller plays for
  // that entry.
  Alphabet pair;
  pair.timing = alphabet.timing;
  pair.handedness = alphabet.handedness;
  if (ok) {
    pair.letters = {alphabet.letters[from], alphabet.letters[to]};
    if (from == to) pair.letters.resize(1);
    pair.release_table.Set(pair.letters.front().name, pair.letters.back().name,
                           {key.kind, key.partial});
  }
  const int second = static_cast<int>(pair.letters.size()) - 1;
  transition_timeline_ = ok ? SpellLetters({0, second}, pair).timeline : Timeline{};
  // Played from the first letter's hold to the second's.
  transition_start_ = ok ? transition_timeline_.letters[0].hold_start : 0;
  transition_span_ = ok ? transition_timeline_.letters[1].hold_end - transition_start_ : 0;
  if (!(key.from == transition_key_.from && key.to == transition_key_.to)) {
    state.transition_time = 0;
  }
  transition_key_ = key;
}

Workspace Preview::Shown(const EditorState& state) const {
  return state.workspace == Workspace::kRelease && transition_timeline_.keys.empty()
             ? Workspace::kLetter
             : state.workspace;
}

Workspace Preview::SamplePose(const Document& doc, const EditorState& state, Phase* pose) const {
  const Workspace shown = Shown(state);
  switch (shown) {
    case Workspace::kWord:
      word_.Sample(pose);
      break;
    case Workspace::kRelease:
      SampleTimeline(transition_timeline_,
                     transition_start_ + std::min(state.transition_time, transition_span_), pose);
      break;
    case Workspace::kLetter: {
      const Letter* letter = doc.FindLetter(state.letter);
      if (state.playing || state.time > 0) {
        SampleTimeline(letter_timeline_, state.time, pose);
      } else if (letter != nullptr && letter->loaded && !letter->gesture.phases.empty()) {
        *pose = letter->gesture.phases[state.phase];
      }
      break;
    }
  }
  return shown;
}

std::string Preview::Caption(const Document& doc, const EditorState& state) const {
  char text[200];
  switch (Shown(state)) {
    case Workspace::kWord:
      std::snprintf(text, sizeof text, "Word preview: \"%.40s%s\", %.2f s", word_.text().c_str(),
                    word_.text().size() > 40 ? "..." : "", word_.time());
      return text;
    case Workspace::kRelease: {
      const Letter* from = doc.FindLetter(state.release_from);
      const Letter* to = doc.FindLetter(state.release_to);
      if (from == nullptr || to == nullptr) break;
      std::snprintf(text, sizeof text, "Transition %s -> %s, %s, %.2f s", from->name.c_str(),
                    to->name.c_str(), TransitionCaption(state).c_str(), state.transition_time);
      return text;
    }
    case Workspace::kLetter:
      break;
  }
  const Letter* letter = doc.FindLetter(state.letter);
  if (letter == nullptr) return "No letter";
  if (state.playing || state.time > 0) {
    std::snprintf(text, sizeof text, "Letter %s, playing, %.2f s", letter->name.c_str(),
                  state.time);
  } else {
    const int hold = letter->gesture.HoldIndex();
    const int last = static_cast<int>(letter->gesture.phases.size()) - 1;
    std::snprintf(text, sizeof text, "Letter %s, phase %d%s", letter->name.c_str(), state.phase + 1,
                  state.phase == hold   ? " (hold)"
                  : state.phase == last ? " (release)"
                                        : "");
  }
  return text;
}

}  // namespace dactyl::editor
