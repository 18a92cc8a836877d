// SPDX-License-Identifier: MIT
// A release suggestion as text, for comparing two suggestions exactly.
#ifndef DACTYL_TESTS_COLLISION_SUGGESTION_TEXT_H_
#define DACTYL_TESTS_COLLISION_SUGGESTION_TEXT_H_

#include <cstdio>
#include <string>

#include "dactyl/collision/alphabet_collisions.h"

namespace dactyl::testing {

// Every field of a suggestion, floats exactly ("%a"): equal texts, equal
// suggestions.
inline std::string SuggestionText(const ReleaseSuggestion& s) {
  auto contact = [](const SweptContact& c) {
    char text[96];
    std::snprintf(text, sizeof text, "%d/%d %a@%a", c.contact.capsule_a, c.contact.capsule_b,
                  c.contact.depth, c.time);
    return std::string(text);
  };
  char text[64];
  std::snprintf(text, sizeof text, "%d->%d %d %d ", s.from, s.to, s.direct_collides,
                s.release_collides);
  return text + contact(s.direct_worst) + " " + contact(s.release_worst);
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_COLLISION_SUGGESTION_TEXT_H_
