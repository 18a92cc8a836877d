// SPDX-License-Identifier: MIT
// Speller: UTF-8 text -> Timeline.
//
// Letters match the alphabet's letters case-insensitively (after Unicode NFC
// and simple lower-casing, so "Č" and "č" match, and "ß" is not "ss"); a
// letter may be several characters (Czech "CH") and the longest match wins.
// A space or line break ends a word: its last letter is held longer and a
// word pause follows. Punctuation gives a pause (longer for . ! ?). A letter
// repeated inside a word (the LL of HELLO) slides aside. The release table
// decides each release. Anything else is skipped and reported.
#ifndef DACTYL_MOTION_SPELLER_H_
#define DACTYL_MOTION_SPELLER_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dactyl/motion/alphabet.h"
#include "dactyl/motion/timeline.h"

namespace dactyl {

struct SpellOptions {
  // Global speed factor: 1 is the alphabet's own pace, 2 twice as fast.
  // Clamped to [kMinSpeed, kMaxSpeed].
  float speed = 1;
  // Who decides each release: the alphabet's release table, or (to compare
  // the two paths of a transition) always play or always skip it.
  enum class Releases { kTable, kAlwaysPlay, kAlwaysSkip };
  Releases releases = Releases::kTable;
};

inline constexpr float kMinSpeed = 0.1f;
inline constexpr float kMaxSpeed = 10.f;

// Text that could not be spelled.
struct SkippedText {
  enum class Reason { kNotInAlphabet, kLetterNotLoaded, kInvalidUtf8 };
  size_t offset = 0;  // Byte range in the spelled text.
  size_t length = 0;
  Reason reason = Reason::kNotInAlphabet;
};

struct SpellResult {
  Timeline timeline;
  std::vector<SkippedText> skipped;
};

SpellResult Spell(std::string_view text, const Alphabet& alphabet,
                  const SpellOptions& options = {});

// Spells the letters alphabet.letters[ids[i]] one after another, as one
// word, with no text to match: for tools that time or check transitions.
SpellResult SpellLetters(const std::vector<int>& ids, const Alphabet& alphabet,
                         const SpellOptions& options = {});

// The key under which letter names and text are matched: NFC, lower case.
std::string FoldForMatching(std::string_view utf8);

}  // namespace dactyl

#endif  // DACTYL_MOTION_SPELLER_H_
