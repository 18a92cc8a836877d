// SPDX-License-Identifier: MIT
#include "command_data.h"

#include <cstdio>

#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/mesh_io.h"

namespace dactyl::cli {
namespace {

void PrintErrors(const Problems& problems) {
  for (const Problem& p : problems) {
    if (p.severity == Severity::kError) std::fprintf(stderr, "%s\n", p.ToString().c_str());
  }
}

}  // namespace

std::optional<Alphabet> LoadAlphabetOrReport(const std::string& dir) {
  Result<Alphabet> loaded = LoadAlphabet(dir);
  PrintErrors(loaded.problems);
  if (!loaded.value) return std::nullopt;
  return std::move(*loaded.value);
}

std::optional<HandModel> LoadHandOrReport(const std::string& data) {
  Result<HandModel> model = LoadHandModel(DefaultHandModelPath(data));
  PrintErrors(model.problems);
  if (!model.ok()) return std::nullopt;
  return std::move(*model.value);
}

std::optional<std::vector<Mesh>> LoadMeshesOrReport(const HandModel& model,
                                                    const std::string& data) {
  Result<std::vector<Mesh>> meshes = LoadHandMeshes(model, DefaultHandModelPath(data));
  PrintErrors(meshes.problems);
  if (!meshes.ok()) return std::nullopt;
  return std::move(*meshes.value);
}

}  // namespace dactyl::cli
