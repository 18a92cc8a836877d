// SPDX-License-Identifier: MIT
// Timeline: spelled text compiled into timed poses.
//
// A timeline is a list of keys (a time and a pose) and the letters they
// belong to. Between two keys each DOF moves from one value to the other
// along an eased curve that never leaves the two values: the hand starts and
// stops smoothly at "stop" keys (holds, pauses, the ends) and moves through
// the other keys (leading phases, releases) without stopping. No strings or
// maps: sampling is cheap and allocation-free (see sample.h).
#ifndef DACTYL_MOTION_TIMELINE_H_
#define DACTYL_MOTION_TIMELINE_H_

#include <cstddef>
#include <vector>

#include "dactyl/model/phase.h"
#include "dactyl/motion/partial_release.h"

namespace dactyl {

struct TimelineKey {
  float time = 0;  // Seconds from the start.
  Phase pose;
  int letter = -1;    // Index into Timeline::letters.
  int phase = -1;     // Index of the phase in the letter's gesture.
  bool stop = false;  // The hand is at rest at this key.
};

// One spelled letter.
struct TimelineLetter {
  int letter_id = -1;      // Index into Alphabet::letters.
  size_t text_offset = 0;  // Byte range of the letter in the spelled text.
  size_t text_length = 0;
  float start = 0;             // The hand starts moving toward the letter.
  float hold_start = 0;        // The hold phase is reached.
  float hold_end = 0;          // The hand leaves the hold phase.
  float end = 0;               // The next letter's motion starts (or the end).
  bool release_played = true;  // The letter's release phase is played.
  // A partial release was played instead (release_played is false): these
  // chains passed through a via pose on the way to the next letter.
  bool partial = false;
  ChainMask partial_chains = 0;
  bool word_end = false;  // Last letter of a word.
  bool doubled = false;   // Repeats the letter before it (slid aside).
  int first_key = 0;      // Index of the letter's first key.
};

struct Timeline {
  std::vector<TimelineKey> keys;        // Sorted by time.
  std::vector<TimelineLetter> letters;  // In spelling order.

  // Time of the last key, or 0 when empty.
  float Duration() const { return keys.empty() ? 0.f : keys.back().time; }
};

}  // namespace dactyl

#endif  // DACTYL_MOTION_TIMELINE_H_
