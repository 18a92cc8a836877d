// SPDX-License-Identifier: MIT
// dactyl check --confusable DIR: the pairs of letters whose holds look
// alike from the viewer's view.
#include <cstdio>
#include <string>

#include "command.h"
#include "dactyl/analysis/confusability.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/silhouettes.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/model/dof.h"

namespace dactyl::cli {

int RunConfusable(const Args& args, const std::string& dir, const std::string& data) {
  const std::optional<Alphabet> alphabet = LoadAlphabetOrReport(dir);
  if (!alphabet) return kExitProblems;
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  std::vector<LetterLikeness> pairs = CompareHolds(*alphabet, *model);
  if (const std::optional<HandMeshes> meshes = LoadHandMeshesOrReport(*model, data, {})) {
    const Problems p = MeasureSilhouetteOverlap(*alphabet, *model, *meshes, 160, &pairs);
    if (p.HasErrors()) {
      std::fprintf(stderr, "dactyl: no silhouettes (%s); the landmarks alone\n",
                   p.empty() ? "no GL" : p[0].message.c_str());
    }
  }
  const bool all = args.Has("--all");
  int flagged = 0;
  std::printf(
      "%s: pairs whose holds look alike from the viewer's view (landmarks within %.0f mm RMS, "
      "or within %.0f mm with silhouettes overlapping %.0f %% or more):\n",
      dir.c_str(), 1000 * kAlikeDistance, 1000 * kAlikeWithOverlap, 100 * kAlikeOverlap);
  for (const LetterLikeness& l : pairs) {
    const bool alike = LooksAlike(l);
    flagged += alike;
    if (!alike && !all) continue;
    std::string separate;
    for (int k = 0; k < 3; ++k) {
      if (l.separating[k] < 0) continue;
      if (!separate.empty()) separate += ", ";
      separate +=
          std::string(GetDofInfo(l.separating[k]).name) + (l.direction[k] > 0 ? " +" : " -");
    }
    std::printf("  %s / %s: landmarks %.1f mm apart", alphabet->letters[l.a].name.c_str(),
                alphabet->letters[l.b].name.c_str(), 1000 * l.distance);
    if (l.overlap >= 0) std::printf(", silhouettes %.0f %% overlap", 100 * l.overlap);
    std::printf("%s; set apart by %s\n", alike ? "" : " (not alike)", separate.c_str());
  }
  std::printf("%d of %zu pairs look alike\n", flagged, pairs.size());
  return kExitOk;
}

}  // namespace dactyl::cli
