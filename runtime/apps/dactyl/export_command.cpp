// SPDX-License-Identifier: MIT
// dactyl export DIR TEXT --out FILE.glb|.gltf: the spelled text as a glTF
// 2.0 asset (runtime/include/dactyl/export/gltf_export.h).
#include <chrono>
#include <cstdio>

#include "command.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/output_caps.h"
#include "dactyl/app/text_input.h"
#include "dactyl/export/gltf_export.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/motion/speller.h"
#include "output_files.h"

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

Options:
  --out FILE      the .glb or .gltf to write (written whole or not at all)
  --text TEXT     the text to spell
  --file FILE     spell the UTF-8 text in FILE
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

int RunExport(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2,
                 {"--data", "--out", "--text", "--file", "--speed", "--fps", "--mesh", "--hand",
                  "--hand-map"},
                 {"--left"}, &args)) {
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
  const std::string out = args.Get("--out");
  if (!CheckExtension(out, {".glb", ".gltf"})) return kExitUsage;
  std::string text;
  if (!GatherText(args, 1, &text)) return kExitProblems;
  if (text.empty()) {
    std::fputs("dactyl: no text to export: give TEXT, --text or --file\n", stderr);
    return kExitUsage;
  }
  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[0], data);
  const std::optional<Alphabet> alphabet = LoadAlphabetOrReport(dir);
  if (!alphabet) return kExitProblems;
  const AlphabetFiles own_files(dir, *alphabet);
  const bool gltf = out.size() > 5 && out.compare(out.size() - 5, 5, ".gltf") == 0;
  if (!own_files.CheckNotOverwritten("--out", out) ||
      (gltf && !own_files.CheckNotOverwritten("--out", GltfBufferPath(out)))) {
    return kExitProblems;
  }
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  std::optional<std::vector<Mesh>> meshes;
  std::optional<Skin> skin;
  if (hand_mesh.segments) {
    meshes = LoadMeshesOrReport(*model, data);
    if (!meshes) return kExitProblems;
  } else {
    skin = LoadSkinOrReport(*model, data, hand_mesh);
    if (!skin) return kExitProblems;
  }
  const auto started = std::chrono::steady_clock::now();
  const SpellResult spelled = Spell(text, *alphabet, spell);
  if (spelled.timeline.letters.empty()) {
    std::fprintf(stderr, "dactyl: nothing in '%s' can be spelled with %s\n", text.c_str(),
                 dir.c_str());
    return kExitProblems;
  }
  if (!CheckFrameCount("--out", spelled.timeline.Duration(), fps, "samples")) {
    return kExitProblems;
  }
  const GltfAsset asset = skin ? BuildSkinnedGltf(*model, *skin, spelled.timeline, text, options)
                               : BuildGltf(*model, *meshes, spelled.timeline, text, options);
  const Problems written = WriteGltf(out, asset);
  if (written.HasErrors()) {
    std::fprintf(stderr, "%s\n", written.ToString().c_str());
    return kExitProblems;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "wrote %s: %zu letters, %.3f s of animation, %d nodes, %d joints, %d samples, "
      "%zu KB, in %.2f s\n",
      out.c_str(), spelled.timeline.letters.size(), asset.duration, asset.nodes, asset.joints,
      asset.samples, (asset.json.size() + asset.bin.size()) / 1024, seconds);
  for (const SkippedText& s : spelled.skipped) {
    std::printf(
        "skipped '%s' at byte %zu: not spelled\n",
        ShownSkippedText(text, s.offset, s.length, s.reason == SkippedText::Reason::kInvalidUtf8)
            .c_str(),
        s.offset);
  }
  return kExitOk;
}

}  // namespace dactyl::cli
