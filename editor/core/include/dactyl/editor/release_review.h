// SPDX-License-Identifier: MIT
// The release table against the collision check, for the editor's grid:
// for every ordered pair of letters what the suggestion says, whether the
// direct transition collides and by what, and the table's own entry; the
// counts the panel shows; the transitions that collide even through the
// release, as problems of their gestures. No ImGui.
#ifndef DACTYL_EDITOR_RELEASE_REVIEW_H_
#define DACTYL_EDITOR_RELEASE_REVIEW_H_

#include <string>
#include <vector>

#include "dactyl/app/release_stats.h"
#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/collision/collision.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"
#include "dactyl/progress.h"

namespace dactyl::editor {

// Which cells the grid shows at full strength.
enum class ReleaseFilter { kAll, kDisagrees, kCollides };

class ReleaseReview {
 public:
  explicit ReleaseReview(const HandModel& model);

  // Sweeps every ordered pair of the alphabet's loaded letters (about
  // 15 ms for 26 letters, 8–13 s for 1,000: ReviewWorker runs it on another
  // thread). `progress` counts the paths swept (SuggestReleases); when it
  // stops the sweep the review stays as it was and Update returns false.
  bool Update(const Alphabet& alphabet, const ProgressHook& progress = {});

  // Letter count the review was made for (rows = columns = letters).
  int size() const { return size_; }
  // True when the review was made for `alphabet`'s letters, in its order:
  // rows and columns then name its letters (after a letter is added,
  // deleted, moved or renamed they do not, until the next check).
  bool MadeFor(const Alphabet& alphabet) const;
  // The suggestion for letters[from] -> letters[to]; nullptr when either
  // letter did not load.
  const ReleaseSuggestion* At(int from, int to) const;

  // Counts over the loaded pairs, against `table` (the document's current
  // table: toggling a cell needs no new sweep).
  // (app::ReleaseStats: the counts dactyl check and release suggest print.)
  using Counts = app::ReleaseStats;
  Counts Count(const Alphabet& alphabet) const;

  bool Shows(const Alphabet& alphabet, int from, int to, ReleaseFilter filter) const;

  // The table the suggestion makes: skip wherever the direct path is free,
  // the partial release found elsewhere, or else the release.
  ReleaseTable SuggestedTable(const Alphabet& alphabet) const;

  // "A -> B collides even through the release: thumb_3 / index_2 4.1 mm"
  // for every such pair, as warnings of the first letter's file.
  Problems StuckTransitions(const Alphabet& alphabet, const std::string& dir) const;

  // What a hover shows: the table's entry, the suggestion and the contacts.
  std::string Describe(const Alphabet& alphabet, int from, int to) const;

  // The partial release an author gets for the cell: the table's, the
  // suggestion's, or else every chain all the way toward the release.
  PartialRelease PartialFor(const Alphabet& alphabet, int from, int to) const;

  const CollisionModel& collisions() const { return collisions_; }

 private:
  const HandModel* model_;
  CollisionModel collisions_;
  int size_ = 0;
  std::vector<std::string> names_;              // The letters it was made for.
  std::vector<ReleaseSuggestion> suggestions_;  // As SuggestReleases made them.
  std::vector<int> cells_;  // size_ * size_, row = from: into suggestions_, or -1.
};

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_RELEASE_REVIEW_H_
