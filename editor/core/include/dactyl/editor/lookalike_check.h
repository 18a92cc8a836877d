// SPDX-License-Identifier: MIT
// The editor's Look-alikes tab: `dactyl check --confusable` (the holds'
// projected landmarks, CompareHolds, and their silhouettes' overlap,
// rendered headless in a GL context of the thread's own) on a thread of
// its own, for the alphabet as it was when asked. The result names its
// letters, so it stays readable whatever the author edits meanwhile. One
// run at a time (background_job.h). No ImGui.
#ifndef DACTYL_EDITOR_LOOKALIKE_CHECK_H_
#define DACTYL_EDITOR_LOOKALIKE_CHECK_H_

#include <optional>
#include <string>
#include <vector>

#include "dactyl/analysis/confusability.h"
#include "dactyl/app/load_report.h"
#include "dactyl/editor/background_job.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

struct LookalikeResult {
  // Every pair of loaded letters, closest first, their names beside them.
  struct Pair {
    std::string a, b;
    LetterLikeness likeness;
    bool alike = false;  // LooksAlike: flagged.
  };
  std::vector<Pair> pairs;
  int flagged = 0;
  Problems problems;  // No GL context for the silhouettes: landmarks only.
};

class LookalikeCheck {
 public:
  // `model` and `meshes` must outlive the check.
  LookalikeCheck(const HandModel& model, const app::HandMeshes& meshes)
      : model_(model), meshes_(meshes) {}

  // False (nothing started) while a run is going.
  bool Start(const Alphabet& alphabet);
  bool busy() const { return job_.busy(); }
  // Once, after a run has finished.
  std::optional<LookalikeResult> Poll() { return job_.Poll(); }

 private:
  const HandModel& model_;
  const app::HandMeshes& meshes_;
  BackgroundJob<LookalikeResult> job_;  // Last: joined first.
};

// The silhouettes' size, pixels square (as `dactyl check --confusable`).
inline constexpr int kLookalikeSilhouetteSize = 160;

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_LOOKALIKE_CHECK_H_
