// SPDX-License-Identifier: MIT
// File -> Import pose: a phase fitted to a photo's hand landmarks
// (MediaPipe Hands; landmarks_io.h, pose_fit.h), as one undoable edit of
// the letter's gesture. The hand's place (hand_tx, hand_ty) stays the
// phase's own. No ImGui.
#ifndef DACTYL_EDITOR_POSE_IMPORT_H_
#define DACTYL_EDITOR_POSE_IMPORT_H_

#include <memory>
#include <string>

#include "dactyl/editor/command.h"
#include "dactyl/editor/document.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/pose_fit.h"
#include "dactyl/problem.h"

namespace dactyl::editor {

struct PoseImport {
  Problems problems;                 // Why nothing was fitted, if so.
  std::unique_ptr<Command> command;  // Null when there are errors.
  PoseFit fit;
  std::string summary;  // "Fitted to hand.json: rms 1.9 mm, worst index_dip 3.1 mm".
};

// Reads `path`, fits it and makes the command that puts the pose into
// phase `phase` of `letter`.
PoseImport ImportPose(const Document& doc, LetterId letter, int phase, const HandModel& model,
                      const std::string& path);

}  // namespace dactyl::editor

#endif  // DACTYL_EDITOR_POSE_IMPORT_H_
