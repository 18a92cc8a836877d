// SPDX-License-Identifier: MIT
// dactyl check DIR: validate an alphabet and the hand model.
#include <cstdio>

#include "command.h"
#include "confusable.h"
#include "dactyl/app/release_stats.h"
#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/hand_model_io.h"
#include "progress_line.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp = R"(Usage: dactyl check DIR [--data DIR] [--hand FILE] [--quiet]
       dactyl check --confusable DIR [--all]

Loads the alphabet in DIR (its manifest, every gesture file and the release
table) and the hand model, checks every phase, and the way from each phase
to the next inside a gesture, for parts of the hand passing through each
other, and lists every problem as FILE:LINE: message.
Prints a summary with the share of letter pairs whose release is skipped.

With --confusable, lists instead the pairs of letters whose holds look
alike from the viewer's view, closest first: the 21 joints and fingertips
projected into that view within 12 mm of each other (root mean square), or
within 25 mm with the rendered silhouettes overlapping 80 % or more; each
with the three DOFs of the first letter that would set the two apart
fastest. --all lists every pair.

Options:
  --data DIR    folder holding alphabets/ and assets/ (default: found from
                the program's location)
  --hand FILE   hand-model file (default: DATA/assets/hand/hand.json)
  --quiet       print only the problems
Exit status: 0 no errors (warnings allowed), 1 errors found, 2 bad usage.
)";

}  // namespace

int RunCheck(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2, {"--data", "--hand"}, {"--quiet", "--confusable", "--all"},
                 &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (args.positional.size() != 1) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[0], data);
  if (args.Has("--confusable")) return RunConfusable(args, dir, data);
  const Result<Alphabet> alphabet = LoadAlphabet(dir);
  Problems problems = alphabet.problems;

  const std::string hand_path = args.Get("--hand", data.empty() ? "" : DefaultHandModelPath(data));
  if (hand_path.empty()) {
    problems.AddError("", 0, "no hand model found: pass --hand or --data");
  } else {
    const Result<HandModel> model = LoadHandModel(hand_path);
    problems.Append(model.problems);
    if (model.value && alphabet.value) {
      ProgressLine progress("checking letters");
      problems.Append(CheckPhaseCollisions(*alphabet.value, *model.value, dir,
                                           kDefaultCollisionTolerance, progress.Hook()));
    }
  }
  for (const Problem& p : problems) {
    std::fprintf(stdout, "%s\n", p.ToString().c_str());
  }
  if (!args.Has("--quiet") && alphabet.value) {
    const Alphabet& a = *alphabet.value;
    int loaded = 0;
    for (const Letter& letter : a.letters) loaded += letter.loaded;
    const int n = static_cast<int>(a.letters.size());
    const ReleaseSkipShare share = CountSkippedReleases(a);
    std::printf("%s: %s, %d of %d letters loaded\n", dir.c_str(), a.name.c_str(), loaded, n);
    std::printf("%s\n", KindShareText(share.skipped, share.partial, share.pairs).c_str());
    std::printf("hand model: %s\n", hand_path.c_str());
  }
  if (!args.Has("--quiet")) {
    std::printf("%d error%s, %d warning%s\n", problems.ErrorCount(),
                problems.ErrorCount() == 1 ? "" : "s", problems.WarningCount(),
                problems.WarningCount() == 1 ? "" : "s");
  }
  return problems.HasErrors() ? kExitProblems : kExitOk;
}

}  // namespace dactyl::cli
