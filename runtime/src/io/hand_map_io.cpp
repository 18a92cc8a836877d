// SPDX-License-Identifier: MIT
// The mapping file of a rigged hand (declared in gltf_skin_io.h).
#include <algorithm>
#include <cmath>
#include <iterator>

#include "dactyl/io/file_util.h"
#include "dactyl/io/gltf_skin_io.h"
#include "io/json_util.h"

namespace dactyl {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "dactyl-hand-map";

// R = Rz(z) * Ry(y) * Rx(x): the x rotation acts first (as rest_rotation in
// the hand-model file).
Transform EulerXyzDeg(Vec3 deg) {
  const float k = 0.0174532925f;
  const float cx = std::cos(deg.x * k), sx = std::sin(deg.x * k);
  const float cy = std::cos(deg.y * k), sy = std::sin(deg.y * k);
  const float cz = std::cos(deg.z * k), sz = std::sin(deg.z * k);
  Transform rx, ry, rz;
  rx.y = {0, cx, sx};
  rx.z = {0, -sx, cx};
  ry.x = {cy, 0, -sy};
  ry.z = {sy, 0, cy};
  rz.x = {cz, sz, 0};
  rz.y = {-sz, cz, 0};
  return rz * ry * rx;
}

// An array of three finite numbers, each at most `limit` in magnitude.
bool GetVec3(const json& j, double limit, Vec3* out) {
  if (!j.is_array() || j.size() != 3) return false;
  double v[3];
  for (int i = 0; i < 3; ++i) {
    if (!internal::GetNumber(j[i], &v[i]) || std::fabs(v[i]) > limit) return false;
  }
  *out = {float(v[0]), float(v[1]), float(v[2])};
  return true;
}

void WarnUnknownKeys(const json& j, std::initializer_list<const char*> known,
                     const std::string& path, int line, const std::string& context,
                     Problems* problems) {
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      problems->AddWarning(path, line, context + "unknown key '" + key + "' ignored");
    }
  }
}

bool ParsePlacement(const json& p, const internal::JsonLines& lines, const std::string& path,
                    HandMap* map, Problems* problems) {
  const int line = lines.Of("placement");
  if (!p.is_object()) {
    problems->AddError(path, line, "'placement' must be an object");
    return false;
  }
  WarnUnknownKeys(p, {"mirror", "rotate_deg", "translate", "scale"}, path, line,
                  "placement: ", problems);
  Vec3 rotate, translate;
  double scale = 1;
  bool ok = true;
  if (p.contains("rotate_deg") && !GetVec3(p["rotate_deg"], 3600, &rotate)) {
    problems->AddError(path, lines.Of("rotate_deg"),
                       "placement: 'rotate_deg' must be [x, y, z] in degrees");
    ok = false;
  }
  if (p.contains("translate") && !GetVec3(p["translate"], 1000, &translate)) {
    problems->AddError(path, lines.Of("translate"),
                       "placement: 'translate' must be [x, y, z] in metres");
    ok = false;
  }
  if (p.contains("scale") &&
      (!internal::GetNumber(p["scale"], &scale) || !(scale > 0) || scale > 1000)) {
    problems->AddError(path, lines.Of("scale"),
                       "placement: 'scale' must be a number above 0 (at most 1000)");
    ok = false;
  }
  if (p.contains("mirror")) {
    if (p["mirror"].is_boolean()) {
      map->mirror = p["mirror"].get<bool>();
    } else {
      problems->AddError(path, lines.Of("mirror"),
                         "placement: 'mirror' must be true (a left hand) or false");
      ok = false;
    }
  }
  map->placement = EulerXyzDeg(rotate);
  map->placement.t = translate;
  map->scale = float(scale);
  return ok;
}

bool ParseJoint(const std::string& name, const json& e, int line, const std::string& path,
                HandMapJoint* out, Problems* problems) {
  const std::string context = "joint '" + name + "': ";
  out->line = line;
  if (!e.is_object()) {
    problems->AddError(path, line,
                       context +
                           "must be an object ({\"node\": ..., \"parent\": ..., "
                           "\"correction_deg\": ...})");
    return false;
  }
  WarnUnknownKeys(e, {"node", "parent", "correction_deg"}, path, line, context, problems);
  bool ok = true;
  if (e.contains("node")) {
    if (!e["node"].is_string() || e["node"].get<std::string>().empty()) {
      problems->AddError(path, line, context + "'node' must be the name of a hand-model node");
      ok = false;
    } else {
      out->node = e["node"].get<std::string>();
    }
  }
  if (e.contains("parent")) {
    if (!e["parent"].is_string() || e["parent"].get<std::string>().empty()) {
      problems->AddError(path, line, context + "'parent' must be the name of a joint");
      ok = false;
    } else {
      out->parent = e["parent"].get<std::string>();
    }
  }
  if (e.contains("correction_deg")) {
    Vec3 deg;
    if (!GetVec3(e["correction_deg"], 3600, &deg)) {
      problems->AddError(path, line, context + "'correction_deg' must be [x, y, z] in degrees");
      ok = false;
    } else if (out->node.empty()) {
      problems->AddError(path, line,
                         context +
                             "'correction_deg' needs a 'node' (a joint fixed to its "
                             "parent is not corrected)");
      ok = false;
    } else {
      out->correction = EulerXyzDeg(deg);
    }
  }
  if (!e.contains("node") && !e.contains("parent")) {
    problems->AddWarning(path, line, context + "neither 'node' nor 'parent': nothing to map");
  }
  return ok;
}

}  // namespace

static Result<HandMap> ParseHandMapUnguarded(std::string_view text_view, const std::string& path) {
  Result<HandMap> result;
  Problems& problems = result.problems;
  const std::string text(text_view);
  json j;
  if (!internal::ParseJsonObject(text, path, &j, &problems)) return result;
  const internal::JsonLines lines(text);
  if (!internal::CheckFormatAndVersion(j, lines, path, kFormat, 1, &problems)) return result;
  WarnUnknownKeys(j, {"format", "version", "comment", "source", "placement", "joints"}, path, 0, "",
                  &problems);
  HandMap map;
  map.path = path;
  bool ok = true;
  if (!j.contains("placement")) {
    problems.AddError(path, 1,
                      "missing 'placement' ({\"rotate_deg\": [x, y, z], \"translate\": "
                      "[x, y, z], \"scale\": s})");
    ok = false;
  } else {
    ok = ParsePlacement(j["placement"], lines, path, &map, &problems) && ok;
  }
  if (!j.contains("joints") || !j["joints"].is_object() || j["joints"].empty()) {
    problems.AddError(path, j.contains("joints") ? lines.Of("joints") : 1,
                      "'joints' must be a non-empty object: {\"foreign joint\": {\"node\": "
                      "...}, ...}");
    return result;
  }
  for (const auto& [name, entry] : j["joints"].items()) {
    if (name.empty()) {  // Found by the hand_map fuzzer: "" was taken as a joint.
      problems.AddError(path, lines.Of("joints"), "a joint's name must not be empty");
      ok = false;
      continue;
    }
    HandMapJoint joint;
    // The file's other keys are found by name too: a joint named like one
    // of them ("node", "scale") is not told apart, so is not called twice.
    static const char* const kKeys[] = {"format",    "version", "comment",    "source",
                                        "placement", "joints",  "rotate_deg", "translate",
                                        "scale",     "node",    "parent",     "correction_deg"};
    const bool reserved = std::find(std::begin(kKeys), std::end(kKeys), name) != std::end(kKeys);
    const int line = reserved ? 0 : lines.Of(name);
    if (!reserved && lines.Of(name, 1) != 0) {
      problems.AddError(path, lines.Of(name, 1), "joint '" + name + "' is listed twice");
      ok = false;
    }
    ok = ParseJoint(name, entry, line, path, &joint, &problems) && ok;
    map.joints[name] = joint;
  }
  // A parent cycle among the entries: a chain of listed parents that comes
  // back to where it started (a cycle through joints that are not listed
  // is found with the glTF).
  for (const auto& [name, joint] : map.joints) {
    std::string chain = name;
    std::string at = name;
    for (size_t step = 0; step <= map.joints.size(); ++step) {
      const auto it = map.joints.find(at);
      if (it == map.joints.end() || it->second.parent.empty()) break;
      at = it->second.parent;
      chain += " -> " + at;
      if (at == name) {
        problems.AddError(path, joint.line, "joint '" + name + "': parent cycle: " + chain);
        ok = false;
        break;
      }
    }
  }
  if (ok) result.value = std::move(map);
  return result;
}

Result<HandMap> ParseHandMap(std::string_view json, const std::string& path) {
  return internal::GuardJson<HandMap>(path, [&] { return ParseHandMapUnguarded(json, path); });
}

Result<HandMap> LoadHandMap(const std::string& path) {
  Result<HandMap> result;
  std::string text;
  if (!ReadFile(path, &text, &result.problems)) return result;
  return ParseHandMap(text, path);
}

}  // namespace dactyl
