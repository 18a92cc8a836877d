// SPDX-License-Identifier: MIT
// dactyl spell DIR TEXT: print the timeline of a spelled text.
#include <cstdio>
#include <string>

#include "command.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/text_input.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/motion/speller.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp =
    R"(Usage: dactyl spell DIR [TEXT...] [--file FILE] [--speed S] [--keys]

Spells TEXT (or the contents of FILE) with the alphabet in DIR and prints
the timeline: for each letter its start time, duration and hold (seconds),
and whether its release phase is played, skipped or partial (only the
chains named in the notes move aside, through a via pose).

Options:
  --file FILE   spell the UTF-8 text in FILE
  --speed S     global speed factor (1 = the alphabet's pace; 0.1..10)
  --keys        also print every key of the timeline (time, letter, phase)
  --data DIR    folder holding alphabets/ and assets/
Exit status: 0 spelled, 1 the alphabet or file could not be read, 2 bad usage.
)";

// `utf8` followed by spaces up to `width` characters (printf's %-8s counts
// bytes, so "ß" or "Č" would shift the columns after it).
std::string Padded(const std::string& utf8, size_t width) {
  size_t characters = 0;
  for (char c : utf8) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return utf8 + std::string(width > characters ? width - characters : 0, ' ');
}

}  // namespace

int RunSpell(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2, {"--data", "--file", "--speed"}, {"--keys"}, &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (args.positional.empty() || (args.positional.size() == 1 && !args.Has("--file"))) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  SpellOptions options;
  if (!SpeedOption(args, &options.speed, "dactyl")) {
    return kExitUsage;
  }
  std::string text;
  if (!GatherText(args, 1, &text)) return kExitProblems;

  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[0], data);
  const std::optional<Alphabet> loaded = LoadAlphabetOrReport(dir);
  if (!loaded) return kExitProblems;
  const Alphabet& alphabet = *loaded;

  const SpellResult spelled = Spell(text, alphabet, options);
  const Timeline& timeline = spelled.timeline;
  std::printf("%4s  %-8s %8s %8s %8s  %-8s %s\n", "#", "letter", "start", "duration", "hold",
              "release", "notes");
  for (size_t i = 0; i < timeline.letters.size(); ++i) {
    const TimelineLetter& l = timeline.letters[i];
    std::string notes;
    if (l.word_end) notes += "word end";
    if (l.doubled) notes += notes.empty() ? "doubled" : ", doubled";
    if (l.partial) {
      notes += (notes.empty() ? "" : ", ") + ("moves aside: " + ChainListText(l.partial_chains));
    }
    std::printf("%4zu  %s %8.3f %8.3f %8.3f  %-8s %s\n", i + 1,
                Padded(alphabet.letters[l.letter_id].name, 8).c_str(), l.start, l.end - l.start,
                l.hold_end - l.hold_start,
                l.release_played ? "played"
                : l.partial      ? "partial"
                                 : "skipped",
                notes.c_str());
  }
  if (args.Has("--keys")) {
    std::printf("\n%8s  %-8s %5s  %s\n", "time", "letter", "phase", "stop");
    for (const TimelineKey& k : timeline.keys) {
      const std::string& name = alphabet.letters[timeline.letters[k.letter].letter_id].name;
      std::printf("%8.3f  %s %5d  %s\n", k.time, Padded(name, 8).c_str(), k.phase + 1,
                  k.stop ? "stop" : "");
    }
  }
  for (const SkippedText& s : spelled.skipped)
    std::printf("%s\n", SkippedTextLine(text, s).c_str());
  const size_t n = timeline.letters.size();
  const float duration = timeline.Duration();
  int releases = 0, partial = 0;
  for (const TimelineLetter& l : timeline.letters) {
    releases += l.release_played;
    partial += l.partial;
  }
  // Releases played, partial and skipped count letters; characters the
  // alphabet lacks are counted apart (they were once printed as skipped
  // releases).
  const size_t skipped_releases = n - static_cast<size_t>(releases + partial);
  const size_t not_spelled = spelled.skipped.size();
  std::printf(
      "%zu letter%s in %.3f s (%.2f letters/s), %d release%s played, %d partial, %zu skipped; "
      "%zu character%s not spelled\n",
      n, n == 1 ? "" : "s", duration, duration > 0 ? n / duration : 0.0, releases,
      releases == 1 ? "" : "s", partial, skipped_releases, not_spelled,
      not_spelled == 1 ? "" : "s");
  return kExitOk;
}

}  // namespace dactyl::cli
