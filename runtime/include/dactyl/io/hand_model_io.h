// SPDX-License-Identifier: MIT
// Reading the hand-model file (JSON, lengths in millimetres; see
// docs/file-formats.md). Model space is in metres (transform.h).
#ifndef DACTYL_IO_HAND_MODEL_IO_H_
#define DACTYL_IO_HAND_MODEL_IO_H_

#include <string>
#include <string_view>

#include "dactyl/model/hand_model.h"
#include "dactyl/problem.h"

namespace dactyl {

Result<HandModel> ParseHandModel(std::string_view json, const std::string& path);
Result<HandModel> LoadHandModel(const std::string& path);

}  // namespace dactyl

#endif  // DACTYL_IO_HAND_MODEL_IO_H_
