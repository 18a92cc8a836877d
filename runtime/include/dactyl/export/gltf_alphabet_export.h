// SPDX-License-Identifier: MIT
// A whole alphabet as one glTF 2.0 asset, for engines that play a letter
// at a time: the skinned hand (as BuildSkinnedGltf writes it) with two
// animations a letter that loaded, in the alphabet's order:
//   "A"          the letter spelled alone, from its first phase through its
//                hold (to the moment the hand leaves it);
//   "A release"  from there to the release phase.
// Names are the letters' own ("SCH", "Ä"). Each clip starts at time 0 and
// is timed as the speller times a one-letter word (SpellLetters with the
// alphabet's timing and the speed asked for); its extras hold that word's
// times (seconds of the one-letter timeline) and where the clip's time 0
// sits in it:
//   "extras": {"letter": "A", "clip": "letter", "clip_start": 0,
//              "start": 0, "hold_start": 0.06, "hold_end": 0.2875,
//              "end": 0.3475, "hand": "right"}
// (the release clip: "clip": "release", "clip_start" = hold_end). Every
// clip animates every joint that any clip moves, so a clip played alone
// sets the whole hand.
#ifndef DACTYL_EXPORT_GLTF_ALPHABET_EXPORT_H_
#define DACTYL_EXPORT_GLTF_ALPHABET_EXPORT_H_

#include <string>
#include <vector>

#include "dactyl/export/gltf_export.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/motion/speller.h"

namespace dactyl {

// One letter spelled alone.
struct SpelledLetter {
  int letter_id = -1;  // Index into Alphabet::letters.
  Timeline timeline;   // One letter: timeline.letters[0] holds its times.
};

// Every letter of `alphabet` that loaded, spelled alone with `spell` (the
// one-letter word SpellLetters gives: the hold a word's last letter's,
// then the release), in the alphabet's order. Letters that failed to load
// are left out.
std::vector<SpelledLetter> SpellEachLetter(const Alphabet& alphabet,
                                           const SpellOptions& spell = {});

// The skinned hand with a letter's clip and its release clip for each of
// `letters` (from SpellEachLetter on `alphabet`). options.progress is told
// the clips sampled of all (2 a letter). No letter, or a hand that never
// leaves its bind pose, gives the rigged hand with no animation.
GltfAsset BuildSkinnedAlphabetGltf(const HandModel& model, const Skin& skin,
                                   const Alphabet& alphabet,
                                   const std::vector<SpelledLetter>& letters,
                                   const GltfOptions& options = {});

// The name of a letter's release clip: "A" -> "A release" (its own clip
// is named as the letter).
std::string ReleaseClipName(const std::string& letter);

}  // namespace dactyl

#endif  // DACTYL_EXPORT_GLTF_ALPHABET_EXPORT_H_
