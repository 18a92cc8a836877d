// SPDX-License-Identifier: MIT
// dactyl export DIR TEXT --out FILE.glb|.gltf|.bvh: the spelled text as a
// glTF 2.0 asset (runtime/include/dactyl/export/gltf_export.h) or as BVH
// motion capture (runtime/include/dactyl/export/bvh_export.h); with
// --alphabet every letter as its own clips (gltf_alphabet_export.h).
#include <chrono>
#include <cstdio>

#include "command.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/output_caps.h"
#include "dactyl/app/text_input.h"
#include "dactyl/export/bvh_export.h"
#include "dactyl/export/gltf_alphabet_export.h"
#include "dactyl/export/gltf_export.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/file_util.h"
#include "dactyl/motion/speller.h"
#include "output_files.h"
#include "progress_line.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp = R"(Usage: dactyl export DIR [TEXT...] --out FILE [OPTIONS]

Spells TEXT (or --text, or --file) with the alphabet in DIR and writes the
hand and its animation as glTF 2.0: FILE.glb (one binary file) or FILE.gltf
(JSON, with its buffer in FILE.bin beside it). The asset holds the hand as
one skinned mesh bound to an armature of the hand's joints (or, with
--mesh segments, the node hierarchy with the rigid segment meshes), a skin
material, and one animation "spelling" with the player's timing; the
letters and their times are in the animation's extras.

FILE.bvh writes the hand's joints as BVH motion capture instead: a
hierarchy named after H-Anim (r_elbow, r_wrist, r_thumb1 ... r_pinky3;
l_ with --left), one frame a sample at --fps, centimetres and degrees
(channel order in docs/export.md). --mesh, --hand and --hand-map shape a
glTF's mesh and have no meaning for it.

With --alphabet (and no text) the asset holds every letter of the alphabet
as two animations of the skinned hand: one named as the letter ("A", "SCH"),
from its first phase through its hold, and "A release", from the hold to
the release phase, each timed as the letter spelled alone.

Options:
  --out FILE      the .glb, .gltf or .bvh to write (written whole or not at
                  all)
  --text TEXT     the text to spell
  --file FILE     spell the UTF-8 text in FILE
  --alphabet      every letter as its own clips instead of a text (.glb, .gltf)
  --speed S       spelling speed factor, 0.1..10 (default 1)
  --fps N         animation samples a second, 1..240 (default 60)
  --left          a left hand (the right one mirrored)
  --mesh KIND     skin (default: one skinned mesh and an armature) or
                  segments (one rigid mesh a joint)
  --hand FILE.glb       export a rigged glTF hand instead of the bundled skin
  --hand-map FILE.json  how that hand's joints sit on the model
  --data DIR      folder holding alphabets/ and assets/

The animation holds at most 100,000 samples (27 minutes of spelling at
60 fps), checked before it is built; FILE never replaces a file of the
alphabet read.
)";

}  // namespace

namespace {

void PrintSkipped(const std::string& text, const SpellResult& spelled) {
  for (const SkippedText& s : spelled.skipped)
    std::printf("%s\n", SkippedTextLine(text, s).c_str());
}

double SecondsSince(std::chrono::steady_clock::time_point started) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

// --alphabet takes no text and exports the skinned hand only: false after
// saying so.
bool CheckAlphabetOptions(const Args& args, const HandMeshChoice& hand_mesh) {
  if (args.positional.size() > 1 || args.Has("--text") || args.Has("--file")) {
    std::fputs(
        "dactyl: --alphabet exports every letter of the alphabet: give no TEXT, --text or "
        "--file with it\n",
        stderr);
    return false;
  }
  if (hand_mesh.segments) {
    std::fputs(
        "dactyl: --alphabet exports the skinned hand: --mesh segments is for a text's "
        "export\n",
        stderr);
    return false;
  }
  return true;
}

// dactyl export DIR --alphabet: every loaded letter's two clips in `out`.
int ExportAlphabet(const std::string& dir, const Alphabet& alphabet, const HandModel& model,
                   const Skin& skin, const SpellOptions& spell, GltfOptions options,
                   const std::string& out) {
  const auto started = std::chrono::steady_clock::now();
  for (const Letter& letter : alphabet.letters) {
    if (!letter.loaded) {
      std::printf("skipped letter '%s' (%s): it failed to load\n", letter.name.c_str(),
                  letter.file.c_str());
    }
  }
  const std::vector<SpelledLetter> letters = SpellEachLetter(alphabet, spell);
  if (letters.empty()) {
    std::fprintf(stderr, "dactyl: no letter of %s loaded: nothing to export\n", dir.c_str());
    return kExitProblems;
  }
  double duration = 0;
  for (const SpelledLetter& l : letters) duration += l.timeline.Duration();
  if (!CheckFrameCount("--out", duration, static_cast<int>(options.fps), "samples")) {
    return kExitProblems;
  }
  ProgressLine progress("sampling clip");
  options.progress = progress.Hook();
  const GltfAsset asset = BuildSkinnedAlphabetGltf(model, skin, alphabet, letters, options);
  if (!ReportProblems(WriteGltf(out, asset))) return kExitProblems;
  const double seconds = SecondsSince(started);
  std::printf(
      "wrote %s: %zu letters, %d clips, %.3f s of animation, %d joints, %d samples, %zu KB, "
      "in %.2f s\n",
      out.c_str(), letters.size(), asset.animations, asset.duration, asset.joints, asset.samples,
      (asset.json.size() + asset.bin.size()) / 1024, seconds);
  return kExitOk;
}

// The BVH export, once the text is spelled and its length checked.
int WriteBvhExport(const std::string& out, const HandModel& model, const std::string& text,
                   const SpellResult& spelled, const BvhOptions& options,
                   std::chrono::steady_clock::time_point started) {
  ProgressLine progress("sampling frame");
  const BvhMotion motion = BuildBvh(model, spelled.timeline, options, progress.Hook());
  if (!ReportProblems(WriteBvh(out, motion.text))) return kExitProblems;
  std::printf(
      "wrote %s: %zu letters, %.3f s of animation, %d joints, %d frames at %g fps, %zu KB, "
      "in %.2f s\n",
      out.c_str(), spelled.timeline.letters.size(), spelled.timeline.Duration(), motion.joints,
      motion.frames, options.fps, motion.text.size() / 1024, SecondsSince(started));
  PrintSkipped(text, spelled);
  return kExitOk;
}

}  // namespace

int RunExport(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2,
                 {"--data", "--out", "--text", "--file", "--speed", "--fps", "--mesh", "--hand",
                  "--hand-map"},
                 {"--left", "--alphabet"}, &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (args.positional.empty() || !args.Has("--out")) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  const std::string out = args.Get("--out");
  if (!CheckExtension(out, {".glb", ".gltf", ".bvh"})) return kExitUsage;
  const bool bvh = HasExtension(out, ".bvh");
  const bool gltf = HasExtension(out, ".gltf");
  if (bvh) {
    for (const char* flag : {"--mesh", "--hand", "--hand-map"}) {
      if (args.Has(flag)) {
        std::fprintf(stderr, "dactyl: %s: %s shapes a glTF's mesh; a .bvh has none\n", out.c_str(),
                     flag);
        return kExitUsage;
      }
    }
  }
  HandMeshChoice hand_mesh;
  if (!HandMeshOptions(args, &hand_mesh, "dactyl")) return kExitUsage;
  SpellOptions spell;
  GltfOptions options;
  options.left = args.Has("--left");
  int fps = static_cast<int>(options.fps);
  if (!SpeedOption(args, &spell.speed, "dactyl") || !FpsOption(args, 240, &fps, "dactyl")) {
    return kExitUsage;
  }
  options.fps = static_cast<float>(fps);
  const bool whole_alphabet = args.Has("--alphabet");
  if (whole_alphabet && bvh) {
    std::fprintf(stderr, "dactyl: %s: --alphabet writes a glTF (.glb or .gltf) of clips\n",
                 out.c_str());
    return kExitUsage;
  }
  if (whole_alphabet && !CheckAlphabetOptions(args, hand_mesh)) return kExitUsage;
  std::string text;
  if (!whole_alphabet && !GatherText(args, 1, &text)) return kExitProblems;
  if (!whole_alphabet && text.empty()) {
    std::fputs("dactyl: no text to export: give TEXT, --text or --file\n", stderr);
    return kExitUsage;
  }
  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[0], data);
  const std::optional<Alphabet> alphabet = LoadAlphabetOrReport(dir);
  if (!alphabet) return kExitProblems;
  const AlphabetFiles own_files(dir, *alphabet);
  if (!own_files.CheckNotOverwritten("--out", out) ||
      (gltf && !own_files.CheckNotOverwritten("--out", GltfBufferPath(out)))) {
    return kExitProblems;
  }
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  std::optional<std::vector<Mesh>> meshes;
  std::optional<Skin> skin;
  if (bvh) {
    // The joints only: no mesh to load.
  } else if (hand_mesh.segments) {
    meshes = LoadMeshesOrReport(*model, data);
    if (!meshes) return kExitProblems;
  } else {
    skin = LoadSkinOrReport(*model, data, hand_mesh);
    if (!skin) return kExitProblems;
  }
  if (whole_alphabet) return ExportAlphabet(dir, *alphabet, *model, *skin, spell, options, out);
  const auto started = std::chrono::steady_clock::now();
  const SpellResult spelled = Spell(text, *alphabet, spell);
  if (spelled.timeline.letters.empty()) {
    std::fprintf(stderr, "dactyl: nothing in '%s' can be spelled with %s\n", text.c_str(),
                 dir.c_str());
    return kExitProblems;
  }
  if (!CheckFrameCount("--out", spelled.timeline.Duration(), fps, bvh ? "frames" : "samples")) {
    return kExitProblems;
  }
  if (bvh) {
    BvhOptions bvh_options;
    bvh_options.fps = options.fps;
    bvh_options.left = options.left;
    return WriteBvhExport(out, *model, text, spelled, bvh_options, started);
  }
  ProgressLine progress("sampling");
  options.progress = progress.Hook();
  const GltfAsset asset = skin ? BuildSkinnedGltf(*model, *skin, spelled.timeline, text, options)
                               : BuildGltf(*model, *meshes, spelled.timeline, text, options);
  if (!ReportProblems(WriteGltf(out, asset))) return kExitProblems;
  std::printf(
      "wrote %s: %zu letters, %.3f s of animation, %d nodes, %d joints, %d samples, "
      "%zu KB, in %.2f s\n",
      out.c_str(), spelled.timeline.letters.size(), asset.duration, asset.nodes, asset.joints,
      asset.samples, (asset.json.size() + asset.bin.size()) / 1024, SecondsSince(started));
  PrintSkipped(text, spelled);
  return kExitOk;
}

}  // namespace dactyl::cli
