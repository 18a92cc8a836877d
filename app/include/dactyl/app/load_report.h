// SPDX-License-Identifier: MIT
// What the programs load (an alphabet, the hand model and its meshes), with
// one reporting policy: every problem of the load, errors and warnings, is
// printed on stderr as path:line: error|warning: message (at most
// kMaxReported, then a count), and the program goes on with whatever
// loaded: an alphabet whose manifest was read, with its good letters (a
// broken letter is an error and left out; a bad timing value an error and
// its default used); a hand model and meshes only when they loaded whole.
#ifndef DACTYL_APP_LOAD_REPORT_H_
#define DACTYL_APP_LOAD_REPORT_H_

#include <optional>
#include <string>
#include <vector>

#include "dactyl/app/options.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"
#include "dactyl/model/skin.h"
#include "dactyl/motion/alphabet.h"
#include "dactyl/problem.h"

namespace dactyl::app {

inline constexpr size_t kMaxReported = 100;

// Prints `problems` on stderr, as the policy says. True when none is an
// error.
bool ReportProblems(const Problems& problems);

// The alphabet in `dir` (good letters even when others are broken), or
// nothing when its manifest cannot be read.
std::optional<Alphabet> LoadAlphabetOrReport(const std::string& dir);
// The hand model of the data folder `data`.
std::optional<HandModel> LoadHandOrReport(const std::string& data);
// Its meshes, one a node.
std::optional<std::vector<Mesh>> LoadMeshesOrReport(const HandModel& model,
                                                    const std::string& data);
// The skinned hand `choice` names (the bundled skin, or --hand), checked by
// ValidateSkin: the one place the programs get their skin from (the
// segments that choice.segments asks for are the caller's). Nothing when it
// cannot be had (the problems printed).
std::optional<Skin> LoadSkinOrReport(const HandModel& model, const std::string& data,
                                     const HandMeshChoice& choice);

// What a program draws the hand with: the segment meshes (always loaded:
// --mesh segments and the View menu's Segments) and the skin (with --mesh
// segments the bundled one, when it loads, for a window to switch to).
struct HandMeshes {
  std::vector<Mesh> segments;
  std::optional<Skin> skin;
  bool segments_drawn = false;  // --mesh segments.
  const Skin* skin_or_null() const { return skin ? &*skin : nullptr; }
};
std::optional<HandMeshes> LoadHandMeshesOrReport(const HandModel& model, const std::string& data,
                                                 const HandMeshChoice& choice);

}  // namespace dactyl::app

#endif  // DACTYL_APP_LOAD_REPORT_H_
