// SPDX-License-Identifier: MIT
#include "dactyl/editor/pose_import.h"

#include <cstdio>

#include "dactyl/io/landmarks_io.h"

namespace dactyl::editor {

PoseImport ImportPose(const Document& doc, LetterId letter, int phase, const HandModel& model,
                      const std::string& path) {
  PoseImport out;
  const Letter* l = doc.FindLetter(letter);
  if (l == nullptr || !l->loaded || phase < 0 ||
      phase >= static_cast<int>(l->gesture.phases.size())) {
    out.problems.AddError(path, 0, "no phase to import into: select a letter that loaded");
    return out;
  }
  const Result<LandmarksFile> file = LoadLandmarks(path);
  out.problems = file.problems;
  if (!file.ok()) return out;
  LandmarkMap map;
  std::string error;
  if (!map.Init(model, &error)) {
    out.problems.AddError(path, 0, error);
    return out;
  }
  out.fit = FitPose(model, map, file.value->points);
  Gesture after = l->gesture;
  after.phases[phase] = FittedInto(out.fit, after.phases[phase]);
  int worst = 0;
  for (int i = 1; i < kLandmarkCount; ++i) {
    if (out.fit.residual[i] > out.fit.residual[worst]) worst = i;
  }
  char text[200];
  std::snprintf(text, sizeof text,
                "Imported the pose into %s, phase %d: rms %.1f mm, worst %s %.1f mm",
                l->name.c_str(), phase + 1, 1000 * out.fit.rms,
                std::string(LandmarkName(worst)).c_str(), 1000 * out.fit.residual[worst]);
  out.summary = text;
  out.command =
      ReplaceGesture(letter, l->gesture, std::move(after),
                     "Import pose into " + l->name + " phase " + std::to_string(phase + 1));
  return out;
}

}  // namespace dactyl::editor
