// SPDX-License-Identifier: MIT
// The playback of a text apart from any window (the player's, and the
// editor's word preview): the text, its timeline, the playhead, pause and
// speed. Appending text keeps the playhead, so typed letters are spelled as
// they come.
#ifndef DACTYL_APP_PLAYER_STATE_H_
#define DACTYL_APP_PLAYER_STATE_H_

#include <string>
#include <string_view>

#include "dactyl/motion/alphabet.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"

namespace dactyl::app {

class PlayerState {
 public:
  explicit PlayerState(const Alphabet& alphabet, float speed = 1);

  void SetText(std::string text);
  void Append(std::string_view utf8);
  // Removes the last code point.
  void Backspace();
  void Clear() { SetText(""); }
  // Spells the text again after the alphabet changed (the editor's edits),
  // keeping the playhead where it is.
  void Refresh();

  // Moves the playhead by `seconds` of wall time unless paused.
  void Advance(float seconds);
  void Restart() { time_ = 0; }
  // Puts the playhead at `seconds`, held to the timeline (paused or not).
  void Seek(float seconds);
  void TogglePause() { paused_ = !paused_; }
  // Multiplies the speed (clamped to kMinSpeed..kMaxSpeed); the playhead
  // stays on the same point of the text.
  void ScaleSpeed(float factor);

  // The pose at the playhead; the letter is an index into
  // spelled().timeline.letters, or -1.
  TimelineSample Sample(Phase* pose) const;

  const std::string& text() const { return text_; }
  const SpellResult& spelled() const { return spelled_; }
  float time() const { return time_; }
  float speed() const { return speed_; }
  bool paused() const { return paused_; }
  bool finished() const { return time_ >= spelled_.timeline.Duration(); }

 private:
  void Respell();

  const Alphabet& alphabet_;
  std::string text_;
  SpellResult spelled_;
  float time_ = 0;
  float speed_ = 1;
  bool paused_ = false;
};

}  // namespace dactyl::app

#endif  // DACTYL_APP_PLAYER_STATE_H_
