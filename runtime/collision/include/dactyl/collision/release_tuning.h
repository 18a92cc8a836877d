// SPDX-License-Identifier: MIT
// Tuning a letter's release phase so that the hand can leave it for every
// other letter without fingers passing through each other: a seeded local
// search over the finger and thumb DOFs of the release (hand and wrist
// stay), inside the joint limits, keeping the release pose and the way
// into it free and staying close to the author's release.
#ifndef DACTYL_COLLISION_RELEASE_TUNING_H_
#define DACTYL_COLLISION_RELEASE_TUNING_H_

#include "dactyl/collision/collision.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"
#include "dactyl/motion/alphabet.h"

namespace dactyl {

struct ReleaseTuning {
  Phase release;         // The tuned release phase (the old one if no better).
  int stuck_before = 0;  // Letters reached only through a collision.
  int stuck_after = 0;
  float depth_before = 0;  // Their summed deepest contact, metres.
  float depth_after = 0;
  int evaluations = 0;
};

// Tunes alphabet.letters[letter]'s release phase; `iterations` candidate
// releases are tried (each one sweep per letter of the alphabet).
ReleaseTuning TuneRelease(const Alphabet& alphabet, const HandModel& model, int letter,
                          int iterations = 3000, unsigned seed = 1,
                          float tolerance = kDefaultCollisionTolerance);

}  // namespace dactyl

#endif  // DACTYL_COLLISION_RELEASE_TUNING_H_
