// SPDX-License-Identifier: MIT
#include "dactyl/io/reference_images_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "dactyl/io/platform.h"
#include "io/json_util.h"
#include "io/number_format.h"

namespace dactyl {
namespace {

using internal::JsonLines;
using nlohmann::json;

constexpr const char* kFormat = "dactyl-reference-images";
constexpr int kVersion = 1;

// The numbers of an entry, with their ranges.
struct NumberField {
  const char* key;
  float ReferenceImage::*member;
  float lo, hi;
};
constexpr NumberField kNumberFields[] = {
    {"opacity", &ReferenceImage::opacity, 0, 1},
    {"scale", &ReferenceImage::scale, kMinReferenceScale, kMaxReferenceScale},
    {"offset_x", &ReferenceImage::offset_x, -kMaxReferenceOffset, kMaxReferenceOffset},
    {"offset_y", &ReferenceImage::offset_y, -kMaxReferenceOffset, kMaxReferenceOffset},
};

std::string Number(float v) { return internal::FormatFloat(v); }

// One entry of "references"; false (after an error) when it is dropped.
bool ParseEntry(const json& e, const std::string& path, int line, const std::set<std::string>& seen,
                LetterReference* out, Problems* problems) {
  if (!e.is_object()) {
    problems->AddError(path, line, "a reference must be an object with \"letter\" and \"image\"");
    return false;
  }
  if (!e.contains("letter") || !e["letter"].is_string() || e["letter"].get<std::string>().empty()) {
    problems->AddError(path, line, "a reference's 'letter' must be the letter's name");
    return false;
  }
  out->letter = e["letter"].get<std::string>();
  const std::string who = "letter '" + out->letter + "': ";
  if (seen.count(out->letter)) {
    problems->AddError(path, line, who + "a second reference image; only the first is used");
    return false;
  }
  if (!e.contains("image") || !e["image"].is_string() || e["image"].get<std::string>().empty()) {
    problems->AddError(path, line, who + "'image' must be the image file's path");
    return false;
  }
  ReferenceImage& r = out->reference;
  r.image = e["image"].get<std::string>();
  for (const auto& [key, value] : e.items()) {
    if (key == "letter" || key == "image") continue;
    if (key == "placement") {
      if (!value.is_string() || (value != "behind" && value != "beside")) {
        problems->AddError(path, line,
                           who + "'placement' must be \"behind\" or \"beside\", not " +
                               value.dump().substr(0, 24));
        return false;
      }
      r.placement = value == "beside" ? ReferencePlacement::kBeside : ReferencePlacement::kBehind;
      continue;
    }
    const NumberField* field = nullptr;
    for (const NumberField& f : kNumberFields) {
      if (key == f.key) field = &f;
    }
    if (field == nullptr) {
      problems->AddWarning(path, line, who + "unknown key '" + key + "' ignored");
      continue;
    }
    double v = 0;
    if (!internal::GetNumber(value, &v)) {
      problems->AddError(path, line,
                         who + "'" + key + "' must be a number from " + Number(field->lo) + " to " +
                             Number(field->hi) + ", not " + value.dump().substr(0, 24));
      return false;
    }
    // Compared as doubles: 1e39 cast to float first would be undefined.
    const double held = std::clamp(v, double(field->lo), double(field->hi));
    const float clamped = static_cast<float>(held);
    if (held != v) {
      problems->AddWarning(path, line,
                           who + "'" + key + "' " + value.dump().substr(0, 24) +
                               " is out of range (" + Number(field->lo) + " to " +
                               Number(field->hi) + "); " + Number(clamped) + " is used");
    }
    r.*(field->member) = clamped;
  }
  return true;
}

Result<ReferenceImages> Parse(const std::string& text, const std::string& path) {
  Result<ReferenceImages> result;
  Problems& problems = result.problems;
  json j;
  if (!internal::ParseJsonObject(text, path, &j, &problems)) return result;
  const JsonLines lines(text);
  if (!internal::CheckFormatAndVersion(j, lines, path, kFormat, kVersion, &problems)) {
    return result;
  }
  for (const auto& item : j.items()) {
    if (item.key() != "format" && item.key() != "version" && item.key() != "references") {
      problems.AddWarning(path, lines.Of(item.key()), "unknown key '" + item.key() + "' ignored");
    }
  }
  ReferenceImages references;
  if (j.contains("references")) {
    const json& list = j["references"];
    if (!list.is_array()) {
      problems.AddError(path, lines.Of("references"),
                        "'references' must be an array of {\"letter\": .., \"image\": ..}");
      return result;
    }
    std::set<std::string> seen;
    int letters = 0;  // Entries with a "letter" key so far: its line is theirs.
    for (const json& e : list) {
      const bool named = e.is_object() && e.contains("letter");
      const int line = named ? lines.Of("letter", letters++) : lines.Of("references");
      LetterReference entry;
      if (!ParseEntry(e, path, line != 0 ? line : lines.Of("references"), seen, &entry,
                      &problems)) {
        continue;
      }
      seen.insert(entry.letter);
      references.push_back(std::move(entry));
    }
  }
  result.value = std::move(references);
  return result;
}

bool IsAbsolute(const std::string& path) { return !path.empty() && path[0] == '/'; }

}  // namespace

std::string_view ReferencePlacementName(ReferencePlacement p) {
  return p == ReferencePlacement::kBeside ? "beside" : "behind";
}

void ReferenceImage::Clamp() {
  const ReferenceImage defaults;
  for (const NumberField& f : kNumberFields) {
    float& v = this->*(f.member);
    v = std::isnan(v) ? defaults.*(f.member) : std::clamp(v, f.lo, f.hi);
  }
}

bool ReferenceImage::operator==(const ReferenceImage& o) const {
  return image == o.image && placement == o.placement && opacity == o.opacity && scale == o.scale &&
         offset_x == o.offset_x && offset_y == o.offset_y;
}

Result<ReferenceImages> ParseReferenceImages(std::string_view json_text, const std::string& path) {
  const std::string text(json_text);
  return internal::GuardJson<ReferenceImages>(path, [&] { return Parse(text, path); });
}

std::string FormatReferenceImages(const ReferenceImages& references) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const LetterReference& entry : references) {
    ReferenceImage r = entry.reference;
    r.Clamp();
    nlohmann::ordered_json e;
    e["letter"] = entry.letter;
    e["image"] = r.image;
    e["placement"] = std::string(ReferencePlacementName(r.placement));
    for (const NumberField& f : kNumberFields) {
      e[f.key] = internal::FloatToShortDouble(r.*(f.member));
    }
    list.push_back(e);
  }
  j["references"] = list;
  // A path that is not UTF-8 (a file name can be any bytes) is written
  // with U+FFFD, not thrown on: the image is then reported as not found.
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Result<ReferenceImages> LoadReferenceImages(const std::string& dir, FileStamp* stamp) {
  Result<ReferenceImages> result;
  const std::string path = JoinPath(dir, kReferencesFileName);
  std::string text;
  bool missing = false;
  if (stamp != nullptr) *stamp = FileStamp{};
  if (!ReadFile(path, &text, &result.problems, kMaxReferencesBytes, &missing)) {
    if (missing) result.value = ReferenceImages{};
    return result;
  }
  if (stamp != nullptr) *stamp = StampOf(text);
  return ParseReferenceImages(text, path);
}

std::string ReferenceImagePath(const std::string& dir, const std::string& image) {
  return IsAbsolute(image) ? image : JoinPath(dir, image);
}

std::string ReferenceImageFileProblem(const std::string& dir, const std::string& image) {
  const std::string path = ReferenceImagePath(dir, image);
  const PathInfo info = StatPath(path);
  if (!info.exists) return "image '" + image + "' not found";
  if (!info.is_file) return "image '" + image + "' is not a file";
  unsigned char head[8] = {};
  FILE* f = OpenFile(path, "rb");
  if (f == nullptr) return "image '" + image + "' cannot be read";
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const bool png = n == 8 && std::equal(head, head + 8, kPng);
  const bool jpeg = n >= 3 && head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff;
  if (!png && !jpeg) return "'" + image + "' is not a PNG or JPEG image";
  return "";
}

std::string ReferenceImageRelativePath(const std::string& dir, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // UTF-8 in and out (u8path), whatever the system's narrow encoding.
  const fs::path image = fs::absolute(fs::u8path(path), ec).lexically_normal();
  if (ec) return path;
  const fs::path folder = fs::absolute(fs::u8path(dir), ec).lexically_normal();
  if (ec) return image.generic_u8string();
  const fs::path relative = image.lexically_relative(folder);
  return relative.empty() ? image.generic_u8string() : relative.generic_u8string();
}

}  // namespace dactyl
