// SPDX-License-Identifier: MIT
#include "dactyl/io/landmarks_io.h"

#include <cmath>

#include "dactyl/io/file_util.h"
#include "io/json_util.h"

namespace dactyl {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "dactyl-hand-landmarks";
constexpr size_t kMaxLandmarksBytes = 1 << 20;

// "landmark 7 (index_dip)".
std::string Named(int i) {
  return "landmark " + std::to_string(i) + " (" + std::string(LandmarkName(i)) + ")";
}

// Landmark `i`'s coordinates, as {"x":..,"y":..,"z":..} or [x, y, z]; false
// after an error.
bool ReadPoint(const json& j, int i, const std::string& path, int line, Vec3* out,
               Problems* problems) {
  double v[3];
  static const char* const kAxes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const json* value = nullptr;
    if (j.is_object() && j.contains(kAxes[a])) value = &j[kAxes[a]];
    if (j.is_array() && j.size() == 3) value = &j[a];
    if (value == nullptr) {
      problems->AddError(path, line,
                         Named(i) + " must be {\"x\": .., \"y\": .., \"z\": ..} or [x, y, z]");
      return false;
    }
    if (!internal::GetNumber(*value, &v[a]) || std::fabs(v[a]) > 1e6) {
      problems->AddError(path, line,
                         Named(i) + ": '" + kAxes[a] + "' is not a finite number (" +
                             value->dump().substr(0, 24) + ")");
      return false;
    }
  }
  *out = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
  return true;
}

Result<LandmarksFile> Parse(const std::string& text, const std::string& path) {
  Result<LandmarksFile> result;
  Problems& problems = result.problems;
  json j;
  if (!internal::ParseJsonObject(text, path, &j, &problems)) return result;
  const internal::JsonLines lines(text);
  if (!internal::CheckFormatAndVersion(j, lines, path, kFormat, 1, &problems)) return result;
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    if (key != "format" && key != "version" && key != "space" && key != "handedness" &&
        key != "image_size" && key != "landmarks") {
      problems.AddWarning(path, lines.Of(key), "unknown key '" + key + "' ignored");
    }
  }
  LandmarksFile file;
  if (!j.contains("space") || !j["space"].is_string() ||
      (j["space"] != "world" && j["space"] != "image")) {
    problems.AddError(path, j.contains("space") ? lines.Of("space") : 1,
                      "'space' must be \"world\" (MediaPipe's world landmarks, metres) or "
                      "\"image\" (its normalized image landmarks)");
    return result;
  }
  file.space = j["space"] == "world" ? LandmarksFile::Space::kWorld : LandmarksFile::Space::kImage;
  if (j.contains("handedness")) {
    const json& h = j["handedness"];
    if (!h.is_string() || (h != "Right" && h != "Left")) {
      problems.AddError(path, lines.Of("handedness"), "'handedness' must be \"Right\" or \"Left\"");
      return result;
    }
    file.left = h == "Left";
  }
  double width = 1, height = 1;
  if (j.contains("image_size")) {
    const json& s = j["image_size"];
    if (!s.is_array() || s.size() != 2 || !internal::GetNumber(s[0], &width) ||
        !internal::GetNumber(s[1], &height) || !(width >= 1 && height >= 1) || width > 1e6 ||
        height > 1e6) {
      problems.AddError(path, lines.Of("image_size"),
                        "'image_size' must be [width, height] in pixels");
      return result;
    }
  }
  if (!j.contains("landmarks") || !j["landmarks"].is_array()) {
    problems.AddError(path, j.contains("landmarks") ? lines.Of("landmarks") : 1,
                      "'landmarks' must be an array of the hand's 21 landmarks");
    return result;
  }
  const json& list = j["landmarks"];
  if (list.size() != kLandmarkCount) {
    problems.AddError(path, lines.Of("landmarks"),
                      std::to_string(list.size()) +
                          " landmarks; MediaPipe Hands gives 21 (the wrist, then the thumb's "
                          "CMC, MCP, IP and tip, then each finger's MCP, PIP, DIP and tip)");
    return result;
  }
  int objects = 0;  // Landmarks written as objects so far.
  for (int i = 0; i < kLandmarkCount; ++i) {
    // The line of its "x", when written as an object.
    const int line = list[i].is_object() ? lines.Of("x", objects++) : lines.Of("landmarks");
    Vec3 p;
    if (!ReadPoint(list[i], i, path, line != 0 ? line : lines.Of("landmarks"), &p, &problems)) {
      return result;
    }
    if (file.space == LandmarksFile::Space::kImage) {
      // Normalized by the image's width and height; z on the width's scale.
      p = {static_cast<float>(p.x * width), static_cast<float>(p.y * height),
           static_cast<float>(p.z * width)};
    }
    // MediaPipe: x right, y down, z away from the camera. Ours: y up, z
    // toward the viewer; a left hand mirrored onto the right-hand model.
    file.points[i] = {file.left ? -p.x : p.x, -p.y, -p.z};
  }
  float spread = 0;
  for (int i = 1; i < kLandmarkCount; ++i) {
    const Vec3 d = file.points[i] - file.points[0];
    spread = std::fmax(spread, Dot(d, d));
  }
  if (!(spread > 1e-12f)) {
    problems.AddError(path, lines.Of("landmarks"), "the landmarks are all in one place");
    return result;
  }
  result.value = file;
  return result;
}

}  // namespace

Result<LandmarksFile> ParseLandmarks(std::string_view json_text, const std::string& path) {
  const std::string text(json_text);
  return internal::GuardJson<LandmarksFile>(path, [&] { return Parse(text, path); });
}

Result<LandmarksFile> LoadLandmarks(const std::string& path) {
  Result<LandmarksFile> result;
  std::string text;
  if (!ReadFile(path, &text, &result.problems, kMaxLandmarksBytes)) return result;
  return ParseLandmarks(text, path);
}

}  // namespace dactyl
