// SPDX-License-Identifier: MIT
#include "dactyl/io/hand_model_io.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "dactyl/io/file_util.h"
#include "dactyl/model/dof.h"
#include "io/json_util.h"

namespace dactyl {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "dactyl-hand-model";
constexpr float kMmToM = 0.001f;
constexpr float kCmToM = 0.01f;
constexpr double kMaxMm = 10000;

Transform RotationX(float deg) {
  const float r = deg * 0.0174532925f, c = std::cos(r), s = std::sin(r);
  Transform t;
  t.y = {0, c, s};
  t.z = {0, -s, c};
  return t;
}
Transform RotationY(float deg) {
  const float r = deg * 0.0174532925f, c = std::cos(r), s = std::sin(r);
  Transform t;
  t.x = {c, 0, -s};
  t.z = {s, 0, c};
  return t;
}
Transform RotationZ(float deg) {
  const float r = deg * 0.0174532925f, c = std::cos(r), s = std::sin(r);
  Transform t;
  t.x = {c, s, 0};
  t.y = {-s, c, 0};
  return t;
}

// A JSON array of three finite numbers.
bool GetVec3(const json& j, Vec3* out) {
  if (!j.is_array() || j.size() != 3) return false;
  double v[3];
  for (int i = 0; i < 3; ++i) {
    if (!internal::GetNumber(j[i], &v[i]) || std::fabs(v[i]) > kMaxMm) {
      return false;
    }
  }
  *out = {float(v[0]), float(v[1]), float(v[2])};
  return true;
}

// "x", "-y", ...: the axis index and its sign.
bool ParseAxis(const std::string& text, int* axis, float* sign) {
  std::string_view t(text);
  *sign = 1;
  if (!t.empty() && t[0] == '-') {
    *sign = -1;
    t.remove_prefix(1);
  }
  if (t == "x")
    *axis = 0;
  else if (t == "y")
    *axis = 1;
  else if (t == "z")
    *axis = 2;
  else
    return false;
  return true;
}

bool ParseChannel(const json& j, const std::string& context, const std::string& path, int line,
                  float dip_factor, Channel* out, Problems* problems) {
  auto error = [&](const std::string& message) {
    problems->AddError(path, line, context + message);
    return false;
  };
  if (!j.is_object() || !j.contains("dof") || !j["dof"].is_string()) {
    return error("a channel needs a \"dof\" name");
  }
  const std::string dof_name = j["dof"].get<std::string>();
  const std::optional<int> dof = FindDof(dof_name);
  if (!dof) return error("unknown DOF '" + dof_name + "'");
  const bool rotate = j.contains("rotate");
  if (rotate == j.contains("translate")) {
    return error("channel of " + dof_name + " needs exactly one of \"rotate\" and \"translate\"");
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "dof" && key != "rotate" && key != "translate" && key != "scale" && key != "dip") {
      problems->AddWarning(
          path, line, context + "channel of " + dof_name + ": unknown key '" + key + "' ignored");
    }
  }
  const json& axis_json = rotate ? j["rotate"] : j["translate"];
  float sign = 1;
  if (!axis_json.is_string() || !ParseAxis(axis_json.get<std::string>(), &out->axis, &sign)) {
    return error("channel of " + dof_name + ": axis must be one of x, y, z, -x, -y, -z");
  }
  const bool is_cm = GetDofInfo(*dof).unit == DofUnit::kCentimetres;
  if (rotate == is_cm) {
    return error(std::string("channel of ") + dof_name + ": a " + (is_cm ? "length" : "angle") +
                 " can only " + (is_cm ? "translate" : "rotate"));
  }
  double scale = 1;
  if (j.contains("scale") && (!internal::GetNumber(j["scale"], &scale) || std::fabs(scale) > 100)) {
    return error("channel of " + dof_name + ": 'scale' must be a number");
  }
  if (j.contains("dip") && !j["dip"].is_boolean()) {
    return error("channel of " + dof_name + ": 'dip' must be true or false");
  }
  const bool dip = j.contains("dip") && j["dip"].get<bool>();
  out->kind = rotate ? Channel::Kind::kRotate : Channel::Kind::kTranslate;
  out->dof = *dof;
  out->scale = sign * float(scale) * (dip ? dip_factor : 1.f) * (rotate ? 1.f : kCmToM);
  return true;
}

}  // namespace

static Result<HandModel> ParseHandModelUnguarded(std::string_view text_view,
                                                 const std::string& path) {
  Result<HandModel> result;
  Problems& problems = result.problems;
  const std::string text(text_view);
  json j;
  if (!internal::ParseJsonObject(text, path, &j, &problems)) return result;
  const internal::JsonLines lines(text);
  if (!internal::CheckFormatAndVersion(j, lines, path, kFormat, 1, &problems)) return result;
  auto is_string = [&](const char* key, const char* value) {
    return j.contains(key) && j[key].is_string() && j[key].get<std::string>() == value;
  };
  static const char* const kKnown[] = {"format",      "version",      "units",      "comment",
                                       "hand_length", "hand_breadth", "dip_factor", "nodes"};
  for (const auto& [key, value] : j.items()) {
    if (std::find(std::begin(kKnown), std::end(kKnown), key) == std::end(kKnown)) {
      problems.AddWarning(path, lines.Of(key), "unknown key '" + key + "' ignored");
    }
  }
  if (!is_string("units", "mm")) {
    problems.AddError(path, lines.Of("units"), "'units' must be \"mm\"");
    return result;
  }
  double dip_factor = 1;
  if (j.contains("dip_factor") &&
      (!internal::GetNumber(j["dip_factor"], &dip_factor) || dip_factor < 0 || dip_factor > 2)) {
    problems.AddError(path, lines.Of("dip_factor"), "'dip_factor' must be a number in 0..2");
    return result;
  }
  if (!j.contains("nodes") || !j["nodes"].is_array() || j["nodes"].empty()) {
    problems.AddError(path, lines.Of("nodes"), "'nodes' must be a non-empty array");
    return result;
  }
  std::vector<HandNode> nodes;
  std::map<std::string, int> index_of;
  int dof_lines = 0;  // "dof" keys before the node being read.
  int count = 0;
  for (const json& n : j["nodes"]) {
    const bool first = count == 0;  // In the file, whether or not it loads.
    const int line = lines.Of("name", count++);
    // This node's channels' "dof" lines, counted before anything can skip
    // the node (else a later node's channels would be given these lines).
    int channel_occurrence = dof_lines;
    if (n.is_object() && n.contains("channels") && n["channels"].is_array()) {
      for (const json& c : n["channels"]) dof_lines += c.is_object() && c.contains("dof");
    }
    if (!n.is_object() || !n.contains("name") || !n["name"].is_string()) {
      problems.AddError(path, line, "a node needs a \"name\"");
      continue;
    }
    HandNode node;
    node.name = n["name"].get<std::string>();
    const std::string context = "node '" + node.name + "': ";
    static const char* const kNodeKeys[] = {"name",     "parent", "offset", "rest_rotation",
                                            "channels", "length", "radius", "mesh"};
    for (const auto& [key, value] : n.items()) {
      if (std::find(std::begin(kNodeKeys), std::end(kNodeKeys), key) == std::end(kNodeKeys)) {
        problems.AddWarning(path, line, context + "unknown key '" + key + "' ignored");
      }
    }
    if (index_of.count(node.name)) {
      problems.AddError(path, line, context + "name used twice");
      continue;
    }
    if (n.contains("parent") && !n["parent"].is_null()) {
      const std::string parent = n["parent"].is_string() ? n["parent"].get<std::string>() : "";
      const auto it = index_of.find(parent);
      if (it == index_of.end()) {
        problems.AddError(path, line,
                          context + "parent '" + parent + "' must be a node listed before it");
        continue;
      }
      node.parent = it->second;
    } else if (!first) {
      problems.AddError(path, line, context + "only the first node may have no parent");
      continue;
    }
    Vec3 offset;
    if (n.contains("offset") && !GetVec3(n["offset"], &offset)) {
      problems.AddError(path, line, context + "'offset' must be [x, y, z] in mm");
      continue;
    }
    node.offset = offset * kMmToM;
    Vec3 rest;
    if (n.contains("rest_rotation") && !GetVec3(n["rest_rotation"], &rest)) {
      problems.AddError(path, line, context + "'rest_rotation' must be [x, y, z] in degrees");
      continue;
    }
    node.has_rest = rest.x != 0 || rest.y != 0 || rest.z != 0;
    node.rest = RotationZ(rest.z) * RotationY(rest.y) * RotationX(rest.x);
    double length = 0, radius = 0;
    if ((n.contains("length") && !internal::GetNumber(n["length"], &length)) || length < 0 ||
        length > kMaxMm) {
      problems.AddError(path, line, context + "'length' must be a length in mm");
      continue;
    }
    if ((n.contains("radius") && !internal::GetNumber(n["radius"], &radius)) || radius < 0 ||
        radius > kMaxMm) {
      problems.AddError(path, line, context + "'radius' must be a length in mm");
      continue;
    }
    node.length = float(length) * kMmToM;
    node.radius = float(radius) * kMmToM;
    if (n.contains("mesh")) {
      if (!n["mesh"].is_string()) {
        problems.AddError(path, line, context + "'mesh' must be a file name");
        continue;
      }
      node.mesh = n["mesh"].get<std::string>();
    }
    bool channels_ok = true;
    if (n.contains("channels")) {
      if (!n["channels"].is_array()) {
        problems.AddError(path, line, context + "'channels' must be an array");
        continue;
      }
      for (const json& c : n["channels"]) {
        Channel channel;
        const bool has_dof = c.is_object() && c.contains("dof");
        const int channel_line = has_dof ? lines.Of("dof", channel_occurrence++) : 0;
        if (!ParseChannel(c, context, path, channel_line ? channel_line : line, float(dip_factor),
                          &channel, &problems)) {
          channels_ok = false;
          continue;
        }
        // The collision sweep's speed bounds take every joint's distance
        // from the points it turns from the model's lengths: a joint may
        // not slide. Only the root moves the whole hand, before it turns.
        const bool turned =
            !node.channels.empty() && node.channels.back().kind == Channel::Kind::kRotate;
        if (channel.kind == Channel::Kind::kTranslate && (!first || turned)) {
          problems.AddError(path, channel_line ? channel_line : line,
                            context + "channel of " + std::string(GetDofInfo(channel.dof).name) +
                                ": only the first node may translate, before it rotates");
          channels_ok = false;
          continue;
        }
        node.channels.push_back(channel);
      }
    }
    if (!channels_ok) continue;
    index_of[node.name] = static_cast<int>(nodes.size());
    nodes.push_back(std::move(node));
  }
  if (problems.HasErrors()) return result;
  for (int dof = 0; dof < kDofCount; ++dof) {
    bool used = false;
    for (const HandNode& node : nodes) {
      for (const Channel& c : node.channels) used |= c.dof == dof;
    }
    if (!used) {
      problems.AddWarning(path, 0,
                          "DOF " + std::string(GetDofInfo(dof).name) + " drives no channel");
    }
  }
  HandModel model;
  if (!model.Set(std::move(nodes), float(dip_factor))) {
    problems.AddError(path, 0, "inconsistent node tree");
    return result;
  }
  result.value = std::move(model);
  return result;
}

Result<HandModel> ParseHandModel(std::string_view text, const std::string& path) {
  return internal::GuardJson<HandModel>(path, [&] { return ParseHandModelUnguarded(text, path); });
}

Result<HandModel> LoadHandModel(const std::string& path) {
  std::string text;
  Result<HandModel> result;
  if (!ReadFile(path, &text, &result.problems)) return result;
  return ParseHandModel(text, path);
}

}  // namespace dactyl
