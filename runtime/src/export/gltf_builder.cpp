// SPDX-License-Identifier: MIT
#include "export/gltf_builder.h"

#include <algorithm>
#include <cmath>

namespace dactyl::gltf {

using nlohmann::json;

Quat ToQuat(const Transform& t) {
  // Matrix entries m[row][column]; the columns are t.x, t.y, t.z.
  const float m00 = t.x.x, m10 = t.x.y, m20 = t.x.z;
  const float m01 = t.y.x, m11 = t.y.y, m21 = t.y.z;
  const float m02 = t.z.x, m12 = t.z.y, m22 = t.z.z;
  Quat q;
  const float trace = m00 + m11 + m22;
  if (trace > 0) {
    const float s = std::sqrt(trace + 1) * 2;
    q = {(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, s / 4};
  } else if (m00 > m11 && m00 > m22) {
    const float s = std::sqrt(1 + m00 - m11 - m22) * 2;
    q = {s / 4, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s};
  } else if (m11 > m22) {
    const float s = std::sqrt(1 + m11 - m00 - m22) * 2;
    q = {(m01 + m10) / s, s / 4, (m12 + m21) / s, (m02 - m20) / s};
  } else {
    const float s = std::sqrt(1 + m22 - m00 - m11) * 2;
    q = {(m02 + m20) / s, (m12 + m21) / s, s / 4, (m10 - m01) / s};
  }
  const float n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

Transform Local(const Transform& parent, const Transform& child) {
  auto inv_rotate = [&](Vec3 v) {
    return Vec3{Dot(parent.x, v), Dot(parent.y, v), Dot(parent.z, v)};
  };
  return {inv_rotate(child.x), inv_rotate(child.y), inv_rotate(child.z),
          inv_rotate(child.t - parent.t)};
}

void Bounds(const float* data, size_t count, int n, std::vector<float>* lo,
            std::vector<float>* hi) {
  lo->assign(n, INFINITY);
  hi->assign(n, -INFINITY);
  for (size_t i = 0; i < count; ++i) {
    for (int c = 0; c < n; ++c) {
      (*lo)[c] = std::min((*lo)[c], data[i * n + c]);
      (*hi)[c] = std::max((*hi)[c], data[i * n + c]);
    }
  }
}

std::vector<float> SampleTimes(float duration, float fps) {
  std::vector<float> times;
  const float step = 1 / std::max(fps, 1.f);
  for (int i = 0;; ++i) {
    const float t = i * step;
    if (t >= duration - step * 1e-3f) break;
    times.push_back(t);
  }
  times.push_back(duration);
  return times;
}

void AppendRotation(Quat q, std::vector<float>* rotations) {
  const std::vector<float>& r = *rotations;
  if (!r.empty()) {
    const size_t k = r.size() - 4;
    if (q.x * r[k] + q.y * r[k + 1] + q.z * r[k + 2] + q.w * r[k + 3] < 0) {
      q = {-q.x, -q.y, -q.z, -q.w};
    }
  }
  rotations->insert(rotations->end(), {q.x, q.y, q.z, q.w});
}

bool Varies(const std::vector<float>& values, int components) {
  for (size_t i = components; i < values.size(); ++i) {
    if (std::fabs(values[i] - values[i % components]) > 1e-7f) return true;
  }
  return false;
}

json NewAsset(bool vertex_colors) {
  json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "Dactyl (dactyl export)"}};
  gltf["scene"] = 0;
  gltf["bufferViews"] = json::array();
  gltf["accessors"] = json::array();
  const json base = vertex_colors ? json{1.0, 1.0, 1.0, 1.0} : json{0.87, 0.64, 0.52, 1.0};
  gltf["materials"] = json::array(
      {{{"name", "skin"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", base}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.55}}}}});
  return gltf;
}

std::string Serialize(const json& gltf) {
  return gltf.dump(-1, ' ', false, json::error_handler_t::replace);
}

json SpellingExtras(const Timeline& timeline, const std::string& text, bool left) {
  json letters = json::array();
  for (const TimelineLetter& l : timeline.letters) {
    const std::string piece = l.text_offset + l.text_length <= text.size()
                                  ? text.substr(l.text_offset, l.text_length)
                                  : std::string();
    letters.push_back({{"text", piece},
                       {"start", l.start},
                       {"hold_start", l.hold_start},
                       {"hold_end", l.hold_end},
                       {"end", l.end}});
  }
  return {{"text", text}, {"letters", letters}, {"hand", left ? "left" : "right"}};
}

}  // namespace dactyl::gltf
