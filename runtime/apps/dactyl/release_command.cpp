// SPDX-License-Identifier: MIT
// dactyl release suggest DIR: the release table the collision check
// suggests, against the current one. dactyl release tune DIR LETTER...:
// release phases that free the way to every other letter.
#include <chrono>
#include <cstdio>

#include "command.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/release_stats.h"
#include "dactyl/collision/alphabet_collisions.h"
#include "dactyl/collision/release_tuning.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/gesture_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/release_table_io.h"
#include "progress_line.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp =
    R"(Usage: dactyl release suggest DIR [--write] [--all] [--tolerance MM]
       dactyl release tune DIR LETTER... [--write] [--iterations N]

For every ordered pair of letters, sweeps the direct transition (the first
letter's hold straight to the second's first phase) and the path through the
first letter's release phase, as the player interpolates them, and reports
where parts of the hand pass through each other. The suggestion skips the
release wherever the direct transition is free; where it collides, it
searches a partial release: only the chains in the way (thumb, index,
middle, ring, pinky) pass through a via pose part of the way toward the
release, perhaps late or early, while the rest goes straight on. It keeps
the quickest it proves free that is quicker than the whole release.

Prints the pairs where the suggestion and the current table disagree, the
transitions that collide even through the release (problems of those
gestures), how many pairs go direct, partial and through the full release,
and the time the suggestion saves over the current table.

tune searches, for each LETTER, a release phase from which the hand reaches
every letter's first phase without parts passing through each other: it
moves the thumb and finger DOFs of the release (never the hand's place or
the wrist) inside their limits, keeps the release pose and the way into it
free, and changes as little as it can. Run suggest again afterwards.

Options:
  --write          suggest: replace the alphabet's release table with the
                   suggestion; tune: save the tuned gestures
  --all            list every pair, not only the disagreements
  --tolerance MM   penetration allowed before it counts (default 1 mm)
  --iterations N   tune: candidate releases tried per letter (default 3000)
  --data DIR       folder holding alphabets/ and assets/
)";

// Tunes the release phases of the named letters; with --write saves them.
int RunTune(const Args& args, const std::string& dir, const Alphabet& alphabet,
            const HandModel& model, float tolerance) {
  int iterations = 3000;
  if (!IntegerOption(args, "--iterations", 1, 1000000, &iterations)) return kExitUsage;
  int worse = 0;
  for (size_t i = 2; i < args.positional.size(); ++i) {
    const int letter = alphabet.FindLetter(args.positional[i]);
    if (letter < 0 || !alphabet.letters[letter].loaded) {
      std::fprintf(stderr, "dactyl: no loaded letter '%s' in %s\n", args.positional[i].c_str(),
                   dir.c_str());
      return kExitUsage;
    }
    const ReleaseTuning t = TuneRelease(alphabet, model, letter, iterations, 1, tolerance);
    const Letter& l = alphabet.letters[letter];
    std::printf(
        "%s: %d -> %d letters reached only through a collision "
        "(depth %.1f -> %.1f mm, %d releases tried)\n",
        l.name.c_str(), t.stuck_before, t.stuck_after, t.depth_before * 1000, t.depth_after * 1000,
        t.evaluations);
    worse += t.stuck_after > 0;
    if (args.Has("--write") && t.release != l.gesture.Release()) {
      Gesture g = l.gesture;
      g.phases.back() = t.release;
      const Problems p = SaveGesture(JoinPath(dir, l.file), g);
      if (p.HasErrors()) {
        std::fputs(p.ToString().c_str(), stderr);
        return kExitProblems;
      }
      std::printf("wrote %s\n", JoinPath(dir, l.file).c_str());
    }
  }
  return worse > 0 ? kExitProblems : kExitOk;
}

}  // namespace

int RunRelease(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2, {"--data", "--tolerance", "--iterations"}, {"--write", "--all"},
                 &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const bool suggest = args.positional.size() == 2 && args.positional[0] == "suggest";
  const bool tune = args.positional.size() >= 3 && args.positional[0] == "tune";
  if (!suggest && !tune) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  float tolerance_mm = kDefaultCollisionTolerance * 1000;
  if (!NumberOption(args, "--tolerance", 0, 20, &tolerance_mm)) return kExitUsage;
  const float tolerance = tolerance_mm / 1000;
  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[1], data);
  const std::optional<Alphabet> loaded = LoadAlphabetOrReport(dir);
  if (!loaded) return kExitProblems;
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  const Alphabet& alphabet = *loaded;
  if (tune) return RunTune(args, dir, alphabet, *model, tolerance);
  const CollisionModel collisions(*model);
  const auto started = std::chrono::steady_clock::now();
  ProgressLine progress("sweeping paths");
  const std::vector<ReleaseSuggestion> suggestions =
      SuggestReleases(alphabet, *model, tolerance, progress.Hook());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  // Pairs of letters that did not load keep their entries.
  ReleaseTable suggested = alphabet.release_table;
  for (const ReleaseSuggestion& s : suggestions) {
    const std::string& from = alphabet.letters[s.from].name;
    const std::string& to = alphabet.letters[s.to].name;
    const TransitionKind current = alphabet.release_table.Kind(from, to);
    if (s.kind() == TransitionKind::kPartial) {
      suggested.SetPartial(from, to, s.partial);
    } else {
      suggested.SetSkipped(from, to, s.skip());
    }
    if (current != s.kind() || args.Has("--all")) {
      std::printf("%s -> %s: table %s, suggest %s", from.c_str(), to.c_str(),
                  std::string(TransitionKindName(current)).c_str(),
                  std::string(TransitionKindName(s.kind())).c_str());
      if (s.kind() == TransitionKind::kPartial) {
        std::printf(" (%s%s%s: %.0f ms; direct %.0f, release %.0f)",
                    ChainListText(s.partial.chains).c_str(),
                    s.partial.stagger == Stagger::kNone ? "" : ", ",
                    s.partial.stagger == Stagger::kNone
                        ? ""
                        : std::string(StaggerName(s.partial.stagger)).c_str(),
                    1000 * s.partial_seconds, 1000 * s.direct_seconds, 1000 * s.release_seconds);
      }
      if (s.direct_collides) {
        std::printf(" (direct: %s)", DescribeContact(collisions, s.direct_worst.contact).c_str());
      }
      std::printf("\n");
    }
    if (s.release_collides && !s.partial_found) {
      std::printf("%s: warning: %s\n", JoinPath(dir, alphabet.letters[s.from].file).c_str(),
                  DescribeReleaseCollision(alphabet, collisions, s).c_str());
    }
  }
  const ReleaseStats stats = CountReleaseStats(alphabet, suggestions);  // As check counts.
  std::printf("current table: %s\n",
              KindShareText(stats.skipped, stats.partial, stats.pairs).c_str());
  std::printf("suggestion: %s\n", SkipShareText(stats.suggested_skips, stats.pairs).c_str());
  std::printf("suggestion: %s\n",
              PairShareText("partial release", stats.suggested_partial, stats.pairs).c_str());
  std::printf("%s\n", PairShareText("full release", stats.SuggestedFull(), stats.pairs).c_str());
  const double saved = stats.table_seconds - stats.suggested_seconds;
  std::printf(
      "time saved over the current table: %.2f s of %.2f s over the %d pairs (%.1f %%, %.0f ms a "
      "pair)\n",
      saved, stats.table_seconds, stats.pairs,
      stats.table_seconds > 0 ? 100 * saved / stats.table_seconds : 0.0,
      stats.pairs > 0 ? 1000 * saved / stats.pairs : 0.0);
  std::printf(
      "%d disagreement%s; %d transition%s collide even through the release; "
      "checked in %.2f s\n",
      stats.disagreements, stats.disagreements == 1 ? "" : "s", stats.stuck,
      stats.stuck == 1 ? "" : "s", seconds);
  if (args.Has("--write")) {
    Alphabet written = alphabet;
    written.release_table = suggested;
    const Problems p = SaveAlphabetReleaseTable(dir, written);
    if (p.HasErrors()) {
      std::fputs(p.ToString().c_str(), stderr);
      return kExitProblems;
    }
    std::printf("wrote %s\n", JoinPath(dir, alphabet.release_table_file).c_str());
  }
  return kExitOk;
}

}  // namespace dactyl::cli
