// SPDX-License-Identifier: MIT
#include "dactyl/app/load_report.h"

#include <cstdio>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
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
  // TODO: the bundled skin.glb (assets/hand/skin.glb) and --hand FILE.glb;
  // until then the rigid skin made of the segment meshes.
  if (!choice.hand.empty()) {
    std::fprintf(stderr, "%s: error: a rigged hand from --hand cannot be loaded yet\n",
                 choice.hand.c_str());
    return std::nullopt;
  }
  const std::optional<std::vector<Mesh>> meshes = LoadMeshesOrReport(model, data);
  if (!meshes) return std::nullopt;
  std::vector<Transform> rest(model.node_count());
  ComputeForwardKinematics(model, Phase{}, rest.data(), model.node_count());
  Skin skin = SkinFromSegments(model, *meshes, rest.data());
  std::string why;
  if (!ValidateSkin(skin, model, &why)) {
    std::fprintf(stderr, "%s: error: %s\n", DefaultHandModelPath(data).c_str(), why.c_str());
    return std::nullopt;
  }
  return skin;
}

}  // namespace dactyl::app
