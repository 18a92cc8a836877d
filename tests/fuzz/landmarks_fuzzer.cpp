// SPDX-License-Identifier: MIT
// libFuzzer target: the hand-landmarks JSON loader, and the fit of what it
// accepts (the fit must stay finite and inside the limits).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dactyl/io/hand_model_io.h"
#include "dactyl/io/landmarks_io.h"
#include "dactyl/model/pose_fit.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dactyl::HandModel model =
      *dactyl::LoadHandModel(DACTYL_SOURCE_DIR "/assets/hand/hand.json").value;
  static dactyl::LandmarkMap map = [] {
    dactyl::LandmarkMap m;
    std::string error;
    if (!m.Init(model, &error)) std::abort();
    return m;
  }();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const dactyl::Result<dactyl::LandmarksFile> file = dactyl::ParseLandmarks(text, "fuzz.json");
  if (!file.ok()) return 0;
  const dactyl::PoseFit fit = dactyl::FitPose(model, map, file.value->points);
  if (!dactyl::IsWithinLimits(fit.pose) || !std::isfinite(fit.rms)) std::abort();
  return 0;
}
