// SPDX-License-Identifier: MIT
#include "dactyl/editor/collision_check.h"

#include <algorithm>
#include <optional>
#include <utility>

namespace dactyl::editor {

bool SameCollisionInput(const Alphabet& a, const Alphabet& b) {
  return std::equal(a.letters.begin(), a.letters.end(), b.letters.begin(), b.letters.end(),
                    [](const Letter& x, const Letter& y) {
                      return x.name == y.name && x.file == y.file && x.loaded == y.loaded &&
                             x.gesture == y.gesture;
                    });
}

CollisionCheck::CollisionCheck(const HandModel& model)
    : model_(&model), review_(model), worker_(model) {}

void CollisionCheck::Open(const Alphabet& alphabet, const std::string& dir) {
  worker_.Cancel();
  review_ = ReleaseReview(*model_);
  problems_ = Problems();
  dir_ = dir;
  Start(alphabet);
}

void CollisionCheck::Edited(const Alphabet& alphabet) {
  due_ = !SameCollisionInput(alphabet, started_);
}

void CollisionCheck::Start(const Alphabet& alphabet) {
  started_ = alphabet;
  due_ = false;
  worker_.Start(started_, dir_, ++runs_);
}

bool CollisionCheck::Poll() {
  std::optional<ReviewResult> result = worker_.Poll();
  if (!result || due_) return false;
  review_ = std::move(result->review);
  problems_ = std::move(result->problems);
  return true;
}

void CollisionCheck::Finish(const Alphabet& alphabet) {
  if (due_) Start(alphabet);
  worker_.Wait();
  Poll();
}

}  // namespace dactyl::editor
