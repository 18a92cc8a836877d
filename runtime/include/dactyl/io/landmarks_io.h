// SPDX-License-Identifier: MIT
// Hand landmarks files: the 21 landmarks of one hand in MediaPipe Hands'
// layout, in its world (metres) or image (normalized) coordinates, as the
// JSON docs/file-formats.md ("Hand landmarks") describes; read into the
// model's frame as a right hand (a left one mirrored).
#ifndef DACTYL_IO_LANDMARKS_IO_H_
#define DACTYL_IO_LANDMARKS_IO_H_

#include <string>
#include <string_view>

#include "dactyl/model/hand_landmarks.h"
#include "dactyl/problem.h"

namespace dactyl {

struct LandmarksFile {
  enum class Space { kWorld, kImage };
  Space space = Space::kWorld;
  bool left = false;  // The file's hand was a left one (now mirrored).
  // x to the viewer's right, y up, z toward the viewer; the file's units.
  Landmarks points{};
};

Result<LandmarksFile> ParseLandmarks(std::string_view json, const std::string& path);
Result<LandmarksFile> LoadLandmarks(const std::string& path);

}  // namespace dactyl

#endif  // DACTYL_IO_LANDMARKS_IO_H_
