// SPDX-License-Identifier: MIT
#include "dactyl/editor/release_tuner.h"

#include <cstdio>
#include <utility>

namespace dactyl::editor {

bool ReleaseTuner::Start(const Document& doc, LetterId letter, int iterations) {
  const Letter* l = doc.FindLetter(letter);
  if (busy() || l == nullptr || !l->loaded || l->gesture.phases.empty()) return false;
  letter_ = letter;
  before_ = l->gesture;
  return job_.Start([this, alphabet = doc.alphabet(), index = doc.IndexOf(letter), iterations] {
    return TuneRelease(alphabet, model_, index, iterations);
  });
}

std::optional<ReleaseTuner::Outcome> ReleaseTuner::Poll(const Document& doc) {
  const std::optional<ReleaseTuning> result = job_.Poll();
  if (!result) return std::nullopt;
  const Letter* l = doc.FindLetter(letter_);
  Outcome out;
  if (l == nullptr || l->gesture != before_) {
    out.summary = "The letter changed while its release was tuned: nothing applied; tune again.";
    return out;
  }
  const ReleaseTuning& t = *result;
  char text[200];
  std::snprintf(text, sizeof text,
                "%s's release: %d -> %d letters reached only through a collision "
                "(depth %.1f -> %.1f mm)",
                l->name.c_str(), t.stuck_before, t.stuck_after, t.depth_before * 1000,
                t.depth_after * 1000);
  out.summary = text;
  if (t.release == before_.Release()) {
    out.summary += t.stuck_before == 0 ? ": already free, nothing to tune" : ": none better found";
    return out;
  }
  Gesture after = before_;
  after.phases.back() = t.release;
  out.command = ReplaceGesture(letter_, before_, std::move(after), "Tune release of " + l->name);
  return out;
}

}  // namespace dactyl::editor
