// SPDX-License-Identifier: MIT
#include "dactyl/export/gltf_alphabet_export.h"

#include <nlohmann/json.hpp>

#include "export/gltf_skinned_rig.h"

namespace dactyl {
namespace {

using nlohmann::json;

// A clip's extras: the letter, which of its two clips, the one-letter
// word's times and where the clip's time 0 is in them.
json ClipExtras(const std::string& letter, const char* clip, float clip_start,
                const TimelineLetter& times, bool left) {
  return {{"letter", letter},
          {"clip", clip},
          {"clip_start", clip_start},
          {"start", times.start},
          {"hold_start", times.hold_start},
          {"hold_end", times.hold_end},
          {"end", times.end},
          {"hand", left ? "left" : "right"}};
}

}  // namespace

std::string ReleaseClipName(const std::string& letter) { return letter + " release"; }

std::vector<SpelledLetter> SpellEachLetter(const Alphabet& alphabet, const SpellOptions& spell) {
  std::vector<SpelledLetter> spelled;
  for (int id = 0; id < static_cast<int>(alphabet.letters.size()); ++id) {
    if (!alphabet.letters[id].loaded) continue;
    SpelledLetter letter;
    letter.letter_id = id;
    letter.timeline = SpellLetters({id}, alphabet, spell).timeline;
    if (letter.timeline.letters.size() == 1) spelled.push_back(std::move(letter));
  }
  return spelled;
}

GltfAsset BuildSkinnedAlphabetGltf(const HandModel& model, const Skin& skin,
                                   const Alphabet& alphabet,
                                   const std::vector<SpelledLetter>& letters,
                                   const GltfOptions& options) {
  gltf::SkinnedRig rig(model, skin, options);
  std::vector<gltf::SkinnedClip> clips;
  clips.reserve(2 * letters.size());
  const int64_t total = 2 * static_cast<int64_t>(letters.size());
  for (const SpelledLetter& spelled : letters) {
    const std::string& name = alphabet.letters[spelled.letter_id].name;
    const TimelineLetter& times = spelled.timeline.letters.front();
    // The letter through its hold, then the release; a stretch of no
    // length (a speed that makes the release instant) is one sample.
    const float cuts[3] = {0, times.hold_end, times.end};
    for (int part = 0; part < 2; ++part) {
      gltf::SkinnedClip clip;
      clip.name = part == 0 ? name : ReleaseClipName(name);
      rig.Sample(spelled.timeline, cuts[part], cuts[part + 1], &clip);
      clip.extras =
          ClipExtras(name, part == 0 ? "letter" : "release", cuts[part], times, options.left);
      clips.push_back(std::move(clip));
      if (!ReportProgress(options.progress, static_cast<int64_t>(clips.size()), total)) return {};
    }
  }
  rig.AddAnimations(clips);
  return rig.Finish();
}

}  // namespace dactyl
