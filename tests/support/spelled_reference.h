// SPDX-License-Identifier: MIT
// What the reference helpers (gltf_reference_helper.cpp,
// fingertip_reference_helper.cpp) start from: their arguments DIR TEXT FPS
// [--left], and TEXT spelled with the alphabet DIR as `dactyl export`
// spells it (default speed), with the bundled hand.
#ifndef DACTYL_TESTS_SUPPORT_SPELLED_REFERENCE_H_
#define DACTYL_TESTS_SUPPORT_SPELLED_REFERENCE_H_

#include <cstdio>
#include <optional>
#include <string>

#include "dactyl/app/load_report.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/motion/speller.h"

namespace dactyl::testing {

struct SpelledReference {
  std::string data;  // The data folder (alphabets/ and assets/).
  HandModel model;
  Timeline timeline;
  float fps = 0;
  bool left = false;
};

// Reads DIR TEXT FPS [--left] from argv[1..] (--left anywhere after FPS); nullopt after a message
// on stderr (`usage` when the arguments are too few) when anything fails.
inline std::optional<SpelledReference> LoadSpelledReference(int argc, char** argv,
                                                            const char* usage) {
  if (argc < 4) {
    std::fputs(usage, stderr);
    return std::nullopt;
  }
  SpelledReference r;
  for (int i = 4; i < argc; ++i) r.left = r.left || std::string(argv[i]) == "--left";
  r.fps = std::stof(argv[3]);
  r.data = FindDataDir();
  const std::optional<Alphabet> alphabet =
      app::LoadAlphabetOrReport(ResolveAlphabetDir(argv[1], r.data));
  std::optional<HandModel> model = app::LoadHandOrReport(r.data);
  if (!alphabet || !model) return std::nullopt;
  r.model = std::move(*model);
  r.timeline = Spell(argv[2], *alphabet).timeline;
  return r;
}

}  // namespace dactyl::testing

#endif  // DACTYL_TESTS_SUPPORT_SPELLED_REFERENCE_H_
