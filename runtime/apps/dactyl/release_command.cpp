// SPDX-License-Identifier: MIT
// dactyl release suggest DIR: the release table the collision check
// suggests, against the current one.
#include <chrono>
#include <cstdio>

#include "command.h"
#include "dactyl/alphabet_collisions.h"
#include "dactyl/alphabet_io.h"
#include "dactyl/data_paths.h"
#include "dactyl/file_util.h"
#include "dactyl/hand_model_io.h"
#include "dactyl/release_table_io.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp = R"(Usage: dactyl release suggest DIR [--write] [--all] [--tolerance MM]

For every ordered pair of letters, sweeps the direct transition (the first
letter's hold straight to the second's first phase) and the path through the
first letter's release phase, as the player interpolates them, and reports
where parts of the hand pass through each other. The suggestion skips the
release wherever the direct transition is free.

Prints the pairs where the suggestion and the current table disagree, the
transitions that collide even through the release (problems of those
gestures), and the skip percentages.

Options:
  --write          replace the alphabet's release table with the suggestion
  --all            list every pair, not only the disagreements
  --tolerance MM   penetration allowed before it counts (default 1 mm)
  --data DIR       folder holding alphabets/ and assets/
)";

}  // namespace

int RunRelease(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2, {"--data", "--tolerance"}, {"--write", "--all"},
                 &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (args.positional.size() != 2 || args.positional[0] != "suggest") {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  float tolerance = kDefaultCollisionTolerance;
  if (args.Has("--tolerance")) {
    char* end = nullptr;
    const float mm = std::strtof(args.Get("--tolerance").c_str(), &end);
    if (*end != '\0' || !(mm >= 0 && mm <= 20)) {
      std::fputs("dactyl: --tolerance takes millimetres, 0..20\n", stderr);
      return kExitUsage;
    }
    tolerance = mm / 1000;
  }
  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[1], data);
  const Result<Alphabet> loaded = LoadAlphabet(dir);
  for (const Problem& p : loaded.problems) {
    if (p.severity == Severity::kError) std::fprintf(stderr, "%s\n", p.ToString().c_str());
  }
  if (!loaded.value) return kExitProblems;
  const Result<HandModel> model = LoadHandModel(DefaultHandModelPath(data));
  if (!model.ok()) {
    std::fputs(model.problems.ToString().c_str(), stderr);
    return kExitProblems;
  }
  const Alphabet& alphabet = *loaded.value;
  const CollisionModel collisions(*model.value);
  const auto started = std::chrono::steady_clock::now();
  const std::vector<ReleaseSuggestion> suggestions =
      SuggestReleases(alphabet, *model.value, tolerance);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  ReleaseTable suggested;
  int current_skips = 0, suggested_skips = 0, disagreements = 0, stuck = 0;
  for (const ReleaseSuggestion& s : suggestions) {
    const std::string& from = alphabet.letters[s.from].name;
    const std::string& to = alphabet.letters[s.to].name;
    const bool current = alphabet.release_table.IsSkipped(from, to);
    current_skips += current;
    suggested_skips += s.skip();
    suggested.SetSkipped(from, to, s.skip());
    const bool disagrees = current != s.skip();
    disagreements += disagrees;
    if (disagrees || args.Has("--all")) {
      std::printf("%s -> %s: table %s, suggest %s", from.c_str(), to.c_str(),
                  current ? "skip" : "release", s.skip() ? "skip" : "release");
      if (s.direct_collides) {
        std::printf(" (direct: %s)",
                    DescribeContact(collisions, s.direct_worst.contact).c_str());
      }
      std::printf("\n");
    }
    if (s.release_collides) {
      ++stuck;
      const float at = s.release_worst.time;
      std::printf("%s: warning: %s -> %s collides even through the release: %s, %s (%.0f %% of the way)\n",
                  JoinPath(dir, alphabet.letters[s.from].file).c_str(), from.c_str(),
                  to.c_str(), DescribeContact(collisions, s.release_worst.contact).c_str(),
                  at < 1 ? "on the way into the release" : "on the way out of the release",
                  100.0 * (at < 1 ? at : at - 1));
    }
  }
  const int pairs = static_cast<int>(suggestions.size());
  auto percent = [&](int k) { return pairs > 0 ? 100.0 * k / pairs : 0.0; };
  std::printf("current table: release skipped in %d of %d pairs (%.1f %%)\n",
              current_skips, pairs, percent(current_skips));
  std::printf("suggestion: release skipped in %d of %d pairs (%.1f %%)\n",
              suggested_skips, pairs, percent(suggested_skips));
  std::printf("%d disagreement%s; %d transition%s collide even through the release; "
              "checked in %.2f s\n",
              disagreements, disagreements == 1 ? "" : "s", stuck, stuck == 1 ? "" : "s",
              seconds);
  if (args.Has("--write")) {
    const Problems p =
        SaveReleaseTable(JoinPath(dir, alphabet.release_table_file), suggested);
    if (p.HasErrors()) {
      std::fputs(p.ToString().c_str(), stderr);
      return kExitProblems;
    }
    std::printf("wrote %s\n", JoinPath(dir, alphabet.release_table_file).c_str());
  }
  return kExitOk;
}

}  // namespace dactyl::cli
