// SPDX-License-Identifier: MIT
// Fitting a pose to 21 hand landmarks (MediaPipe Hands' layout, in the
// model's frame: x to the viewer's right, y up, z toward the viewer; a
// right hand): the 19 rotation DOFs, inside their limits, that bring the
// model's landmarks (hand_landmarks.h) nearest to the observed ones after
// the best scale and shift, so the fit does not depend on the landmarks'
// units or where they are. Levenberg–Marquardt on a numeric Jacobian, from
// a few starting orientations; the hand's place (hand_tx, hand_ty) stays.
#ifndef DACTYL_MODEL_POSE_FIT_H_
#define DACTYL_MODEL_POSE_FIT_H_

#include <array>

#include "dactyl/model/hand_landmarks.h"
#include "dactyl/model/hand_model.h"
#include "dactyl/model/phase.h"

namespace dactyl {

struct PoseFit {
  Phase pose;
  // Observed landmarks map onto the model as scale * p + shift.
  float scale = 1;
  Vec3 shift;
  // Each landmark's distance from the fitted model's, in model metres
  // (the observed ones scaled), and their root mean square.
  std::array<float, kLandmarkCount> residual{};
  float rms = 0;
  int iterations = 0;
};

// Fits `observed` (finite; not all in one place) on `model` through `map`.
PoseFit FitPose(const HandModel& model, const LandmarkMap& map, const Landmarks& observed);

// The fitted pose put into a phase: its DOFs, with `phase`'s own place in
// signing space (hand_tx, hand_ty), which a photo does not show.
Phase FittedInto(const PoseFit& fit, const Phase& phase);

}  // namespace dactyl

#endif  // DACTYL_MODEL_POSE_FIT_H_
