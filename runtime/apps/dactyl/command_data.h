// SPDX-License-Identifier: MIT
// What the commands load (an alphabet, the hand model and its meshes),
// with the load's errors printed on stderr as path:line: error: message.
#ifndef DACTYL_APPS_DACTYL_COMMAND_DATA_H_
#define DACTYL_APPS_DACTYL_COMMAND_DATA_H_

#include <optional>
#include <string>
#include <vector>

#include "dactyl/motion/alphabet.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/mesh.h"

namespace dactyl::cli {

// The alphabet in `dir` (good letters even when others are broken), or
// nothing when its manifest cannot be read.
std::optional<Alphabet> LoadAlphabetOrReport(const std::string& dir);
// The hand model of the data folder `data`.
std::optional<HandModel> LoadHandOrReport(const std::string& data);
// Its meshes, one a node.
std::optional<std::vector<Mesh>> LoadMeshesOrReport(const HandModel& model,
                                                    const std::string& data);

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_COMMAND_DATA_H_
