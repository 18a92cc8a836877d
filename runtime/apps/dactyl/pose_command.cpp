// SPDX-License-Identifier: MIT
// dactyl pose fit LANDMARKS.json [DIR --letter L --phase N]: a pose fitted
// to a photo's hand landmarks (MediaPipe Hands), printed, or written into a
// letter's phase.
#include <cstdio>
#include <string>

#include "command.h"
#include "dactyl/app/load_report.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/gesture_io.h"
#include "dactyl/io/landmarks_io.h"
#include "dactyl/model/dof.h"
#include "dactyl/model/pose_fit.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp =
    R"(Usage: dactyl pose fit LANDMARKS.json [DIR --letter L --phase N]

Fits the hand's 21 DOFs to 21 hand landmarks in MediaPipe Hands' layout
(its world or normalized image coordinates; docs/file-formats.md, "Hand
landmarks"): the pose whose landmarks come nearest after the best scale and
shift, inside the joint limits (the hand's place, hand_tx and hand_ty,
stays 0). A left hand is mirrored onto the right-hand model. Prints the
pose (one DOF a line, as in a gesture file) and each landmark's residual in
millimetres of the model's hand.

With DIR, --letter and --phase, writes the pose into phase N (1 = the
first) of letter L's gesture in the alphabet folder DIR, keeping the hand's
place that phase had.

Options:
  --letter L    the letter to write into (with DIR and --phase)
  --phase N     its phase, 1 to the number of phases
  --data DIR    folder holding alphabets/ and assets/
Exit status: 0 fitted, 1 a file could not be read or written, 2 bad usage.
)";

}  // namespace

int RunPose(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2, {"--data", "--letter", "--phase"}, {}, &args)) return kExitUsage;
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const bool writes = args.positional.size() == 3;
  if (args.positional.size() < 2 || args.positional.size() > 3 || args.positional[0] != "fit" ||
      writes != args.Has("--letter") || writes != args.Has("--phase")) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  const std::string data = FindDataDir(args.Get("--data"));
  const Result<LandmarksFile> landmarks = LoadLandmarks(args.positional[1]);
  ReportProblems(landmarks.problems);
  if (!landmarks.ok()) return kExitProblems;
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  LandmarkMap map;
  std::string error;
  if (!map.Init(*model, &error)) {
    std::fprintf(stderr, "dactyl: %s\n", error.c_str());
    return kExitProblems;
  }
  const PoseFit fit = FitPose(*model, map, landmarks.value->points);

  std::printf("%s hand, %s landmarks; fitted in %d iterations\n",
              landmarks.value->left ? "left (mirrored)" : "right",
              landmarks.value->space == LandmarksFile::Space::kWorld ? "world" : "image",
              fit.iterations);
  for (int i = 0; i < kDofCount; ++i) {
    const DofInfo& info = GetDofInfo(i);
    std::printf("  <%s>%.1f</%s>\n", std::string(info.name).c_str(), fit.pose[i],
                std::string(info.name).c_str());
  }
  std::printf("residual (mm of the model's hand):\n");
  for (int i = 0; i < kLandmarkCount; ++i) {
    std::printf("  %-11s %5.1f\n", std::string(LandmarkName(i)).c_str(), 1000 * fit.residual[i]);
  }
  std::printf("rms %.1f mm\n", 1000 * fit.rms);
  if (!writes) return kExitOk;

  const std::string dir = ResolveAlphabetDir(args.positional[2], data);
  const std::optional<Alphabet> alphabet = LoadAlphabetOrReport(dir);
  if (!alphabet) return kExitProblems;
  const int letter = alphabet->FindLetter(args.Get("--letter"));
  if (letter < 0 || !alphabet->letters[letter].loaded) {
    std::fprintf(stderr, "dactyl: no loaded letter '%s' in %s\n", args.Get("--letter").c_str(),
                 dir.c_str());
    return kExitUsage;
  }
  Gesture gesture = alphabet->letters[letter].gesture;
  int phase = 0;
  if (!IntegerOption(args, "--phase", 1, static_cast<int>(gesture.phases.size()), &phase)) {
    return kExitUsage;
  }
  gesture.phases[phase - 1] = FittedInto(fit, gesture.phases[phase - 1]);
  const std::string path = JoinPath(dir, alphabet->letters[letter].file);
  const Problems saved = SaveGesture(path, gesture);
  if (saved.HasErrors()) {
    ReportProblems(saved);
    return kExitProblems;
  }
  std::printf("wrote phase %d of %s to %s\n", phase, alphabet->letters[letter].name.c_str(),
              path.c_str());
  return kExitOk;
}

}  // namespace dactyl::cli
