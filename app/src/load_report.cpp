// SPDX-License-Identifier: MIT
#include "dactyl/app/load_report.h"

#include <cstdio>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"
#include "dactyl/model/forward_kinematics.h"

namespace dactyl::app {

bool ReportProblems(const Problems& problems) {
  Problems shown;
  shown.AppendAtMost(problems, kMaxReported);
  for (const Problem& p : shown) std::fprintf(stderr, "%s\n", p.ToString().c_str());
  return !problems.HasErrors();
}

std::optional<Alphabet> LoadAlphabetOrReport(const std::string& dir) {
  Result<Alphabet> loaded = LoadAlphabet(dir);
  ReportProblems(loaded.problems);
  if (!loaded.value) return std::nullopt;
  return std::move(*loaded.value);
}

std::optional<HandModel> LoadHandOrReport(const std::string& data) {
  Result<HandModel> model = LoadHandModel(DefaultHandModelPath(data));
  ReportProblems(model.problems);
  if (!model.ok()) return std::nullopt;
  return std::move(*model.value);
}

std::optional<std::vector<Mesh>> LoadMeshesOrReport(const HandModel& model,
                                                    const std::string& data) {
  Result<std::vector<Mesh>> meshes = LoadHandMeshes(model, DefaultHandModelPath(data));
  ReportProblems(meshes.problems);
  if (!meshes.ok()) return std::nullopt;
  return std::move(*meshes.value);
}

std::optional<Skin> LoadSkinOrReport(const HandModel& model, const std::string& data,
                                     const HandMeshChoice& choice) {
  std::optional<HandMap> map;
  if (!choice.hand_map.empty()) {
    Result<HandMap> loaded = LoadHandMap(choice.hand_map);
    ReportProblems(loaded.problems);
    if (!loaded.ok()) return std::nullopt;
    map = std::move(*loaded.value);
  }
  const std::string path = choice.hand.empty() ? DefaultHandSkinPath(data) : choice.hand;
  Result<Skin> skin = LoadGltfSkin(path, model, map ? &*map : nullptr);
  ReportProblems(skin.problems);
  if (!skin.ok()) return std::nullopt;
  return std::move(*skin.value);
}

std::optional<HandMeshes> LoadHandMeshesOrReport(const HandModel& model, const std::string& data,
                                                 const HandMeshChoice& choice) {
  HandMeshes hand;
  std::optional<std::vector<Mesh>> segments = LoadMeshesOrReport(model, data);
  if (!segments) return std::nullopt;
  hand.segments = std::move(*segments);
  hand.segments_drawn = choice.segments;
  if (!choice.segments) {
    hand.skin = LoadSkinOrReport(model, data, choice);
    if (!hand.skin) return std::nullopt;
  } else {
    // The segments asked for: the bundled skin too, quietly, so that a
    // window can switch to it; a skin that does not load is simply absent.
    Result<Skin> skin = LoadGltfSkin(DefaultHandSkinPath(data), model, nullptr);
    if (skin.ok()) hand.skin = std::move(*skin.value);
  }
  return hand;
}

}  // namespace dactyl::app
