// SPDX-License-Identifier: MIT
#include "dactyl/app/player_state.h"

#include <algorithm>

namespace dactyl::app {

PlayerState::PlayerState(const Alphabet& alphabet, float speed)
    : alphabet_(alphabet), speed_(std::clamp(speed, kMinSpeed, kMaxSpeed)) {
  Respell();
}

void PlayerState::Respell() {
  SpellOptions options;
  options.speed = speed_;
  spelled_ = Spell(text_, alphabet_, options);
}

void PlayerState::Refresh() {
  Respell();
  time_ = std::min(time_, spelled_.timeline.Duration());
}

void PlayerState::SetText(std::string text) {
  text_ = std::move(text);
  time_ = 0;
  Respell();
}

void PlayerState::Append(std::string_view utf8) {
  // A playhead that had reached the end waits there for the new letters.
  time_ = std::min(time_, spelled_.timeline.Duration());
  text_ += utf8;
  Respell();
}

void PlayerState::Backspace() {
  if (text_.empty()) return;
  size_t end = text_.size() - 1;
  while (end > 0 && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) --end;
  text_.resize(end);
  Respell();
  time_ = std::min(time_, spelled_.timeline.Duration());
}

void PlayerState::Advance(float seconds) {
  if (paused_) return;
  time_ = std::min(time_ + seconds, spelled_.timeline.Duration());
}

void PlayerState::Seek(float seconds) {
  // NaN fails both comparisons of clamp: it is the start.
  time_ = seconds >= 0 ? std::min(seconds, spelled_.timeline.Duration()) : 0.f;
}

void PlayerState::ScaleSpeed(float factor) {
  const float old_speed = speed_;
  speed_ = std::clamp(speed_ * factor, kMinSpeed, kMaxSpeed);
  time_ *= old_speed / speed_;
  Respell();
}

TimelineSample PlayerState::Sample(Phase* pose) const {
  return SampleTimeline(spelled_.timeline, time_, pose);
}

}  // namespace dactyl::app
