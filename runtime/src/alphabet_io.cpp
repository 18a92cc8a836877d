// SPDX-License-Identifier: MIT
#include "dactyl/alphabet_io.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <set>

#include "dactyl/gesture_io.h"
#include "dactyl/release_table_io.h"
#include "dactyl/speller.h"
#include "dactyl/file_util.h"
#include "json_util.h"
#include "number_format.h"
#include "release_table_entries.h"

namespace dactyl {
namespace {

using nlohmann::json;
using internal::JsonLines;

constexpr const char* kFormat = "dactyl-alphabet";
constexpr int kVersion = 1;

// The timing settings by manifest key.
struct TimingField {
  const char* key;
  float TimingSettings::*member;
  bool may_be_zero;
};
constexpr TimingField kTimingFields[] = {
    {"rotation_speed", &TimingSettings::rotation_speed, false},
    {"translation_speed", &TimingSettings::translation_speed, false},
    {"min_transition", &TimingSettings::min_transition, true},
    {"hold", &TimingSettings::hold, true},
    {"word_end_hold_factor", &TimingSettings::word_end_hold_factor, false},
    {"word_pause", &TimingSettings::word_pause, true},
    {"clause_pause", &TimingSettings::clause_pause, true},
    {"sentence_pause", &TimingSettings::sentence_pause, true},
    {"double_letter_slide", &TimingSettings::double_letter_slide, true},
};
constexpr double kMaxTimingValue = 1e5;

void ParseTiming(const json& j, const std::string& path, const JsonLines& lines,
                 TimingSettings* timing, Problems* problems) {
  const int line = lines.Of("timing");
  if (!j.is_object()) {
    problems->AddError(path, line, "'timing' must be an object");
    return;
  }
  for (const auto& [key, value] : j.items()) {
    const int key_line = lines.Of(key);
    if (key == "dof_speeds") {
      if (!value.is_object()) {
        problems->AddError(path, key_line, "'dof_speeds' must be an object");
        continue;
      }
      for (const auto& [dof_name, speed] : value.items()) {
        const std::optional<int> dof = FindDof(dof_name);
        double v = 0;
        if (!dof) {
          problems->AddError(path, lines.Of(dof_name),
                             "dof_speeds: unknown DOF '" + dof_name + "'");
        } else if (!internal::GetNumber(speed, &v) || v <= 0 ||
                   v > kMaxTimingValue) {
          problems->AddError(path, lines.Of(dof_name),
                             "dof_speeds: '" + dof_name +
                                 "' must be a positive number");
        } else {
          timing->dof_speeds[*dof] = static_cast<float>(v);
        }
      }
      continue;
    }
    const TimingField* field = nullptr;
    for (const TimingField& f : kTimingFields) {
      if (key == f.key) field = &f;
    }
    if (field == nullptr) {
      problems->AddWarning(path, key_line,
                           "timing: unknown setting '" + key + "' ignored");
      continue;
    }
    double v = 0;
    const bool number = internal::GetNumber(value, &v);
    if (!number || v < 0 || (v == 0 && !field->may_be_zero) ||
        v > kMaxTimingValue) {
      problems->AddError(path, key_line,
                         "timing: '" + key + "' must be a " +
                             (field->may_be_zero ? "non-negative" : "positive") +
                             " number");
      continue;
    }
    timing->*(field->member) = static_cast<float>(v);
  }
}

void ParseLetters(const json& j, const std::string& path,
                  const JsonLines& lines, Alphabet* alphabet,
                  Problems* problems) {
  if (!j.is_array()) {
    problems->AddError(path, lines.Of("letters"),
                       "'letters' must be an array of {\"letter\", \"file\"}");
    return;
  }
  std::map<std::string, int> seen_names;
  std::map<std::string, int> seen_files;
  int index = 0;
  for (const json& entry : j) {
    const int line = lines.Of("letter", index++);
    if (!entry.is_object() || !entry.contains("letter") ||
        !entry["letter"].is_string() || entry["letter"].get<std::string>().empty()) {
      problems->AddError(path, line,
                         "letter " + std::to_string(index) +
                             ": needs a non-empty \"letter\" string");
      continue;
    }
    Letter letter;
    letter.name = entry["letter"].get<std::string>();
    letter.file = letter.name + ".xml";
    if (entry.contains("file")) {
      if (!entry["file"].is_string()) {
        problems->AddError(path, line,
                           "letter '" + letter.name + "': \"file\" must be a string");
        continue;
      }
      letter.file = entry["file"].get<std::string>();
    }
    if (!IsSafeFileName(letter.file)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "': file name '" +
                             letter.file +
                             "' must be a plain name inside the alphabet folder");
      continue;
    }
    const std::string folded = FoldForMatching(letter.name);
    if (seen_names.count(folded)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "' is listed twice (also line " +
                             std::to_string(seen_names[folded]) +
                             "; letters match case-insensitively)");
      continue;
    }
    if (seen_files.count(letter.file)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "': file '" + letter.file +
                             "' is already used (line " +
                             std::to_string(seen_files[letter.file]) + ")");
      continue;
    }
    seen_names[folded] = line;
    seen_files[letter.file] = line;
    alphabet->letters.push_back(std::move(letter));
  }
}

bool ReadString(const json& manifest, const char* key, const std::string& path,
                const JsonLines& lines, std::string* out, Problems* problems) {
  if (!manifest.contains(key)) return false;
  if (!manifest[key].is_string()) {
    problems->AddError(path, lines.Of(key),
                       std::string("'") + key + "' must be a string");
    return false;
  }
  *out = manifest[key].get<std::string>();
  return true;
}

bool IsDirectory(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

bool IsSafeFileName(std::string_view file) {
  return !file.empty() && file != "." && file != ".." &&
         file.find('/') == std::string_view::npos &&
         file.find('\\') == std::string_view::npos &&
         file.find('\0') == std::string_view::npos;
}

static Result<Alphabet> ParseManifestUnguarded(std::string_view text_view,
                                               const std::string& path) {
  Result<Alphabet> result;
  Problems& problems = result.problems;
  const std::string text(text_view);
  json manifest;
  if (!internal::ParseJsonObject(text, path, &manifest, &problems)) {
    return result;
  }
  const JsonLines lines(text);
  Alphabet alphabet;
  std::string format;
  if (!ReadString(manifest, "format", path, lines, &format, &problems) ||
      format != kFormat) {
    problems.AddError(path, lines.Of("format"),
                      std::string("'format' must be \"") + kFormat + "\"");
    return result;
  }
  double version = 0;
  if (!manifest.contains("version") ||
      !internal::GetNumber(manifest["version"], &version) || version < 1) {
    problems.AddError(path, lines.Of("version"),
                      "'version' must be a positive integer");
    return result;
  }
  if (version > kVersion) {
    problems.AddError(path, lines.Of("version"),
                      "version " + internal::FormatFloat(float(version)) +
                          " is newer than this program reads (" +
                          std::to_string(kVersion) + ")");
    return result;
  }
  if (!ReadString(manifest, "name", path, lines, &alphabet.name, &problems)) {
    if (!manifest.contains("name")) {
      problems.AddError(path, 1, "missing 'name'");
    }
  }
  ReadString(manifest, "language", path, lines, &alphabet.language, &problems);
  std::string handedness = "right";
  if (ReadString(manifest, "handedness", path, lines, &handedness, &problems)) {
    if (handedness == "left") {
      alphabet.handedness = Handedness::kLeft;
    } else if (handedness != "right") {
      problems.AddError(path, lines.Of("handedness"),
                        "'handedness' must be \"right\" or \"left\", not '" +
                            handedness + "'");
    }
  }
  if (ReadString(manifest, "release_table", path, lines,
                 &alphabet.release_table_file, &problems) &&
      !IsSafeFileName(alphabet.release_table_file)) {
    problems.AddError(path, lines.Of("release_table"),
                      "release table file '" + alphabet.release_table_file +
                          "' must be a plain name inside the alphabet folder");
    alphabet.release_table_file = "release.xml";
  }
  if (manifest.contains("timing")) {
    ParseTiming(manifest["timing"], path, lines, &alphabet.timing, &problems);
  }
  if (!manifest.contains("letters")) {
    problems.AddError(path, 1, "missing 'letters'");
  } else {
    ParseLetters(manifest["letters"], path, lines, &alphabet, &problems);
  }
  static const std::set<std::string> kKnown = {
      "format", "version", "name", "language", "handedness",
      "release_table", "timing", "letters"};
  for (const auto& [key, value] : manifest.items()) {
    if (!kKnown.count(key)) {
      problems.AddWarning(path, lines.Of(key),
                          "unknown key '" + key + "' ignored");
    }
  }
  result.value = std::move(alphabet);
  return result;
}

Result<Alphabet> ParseManifest(std::string_view text, const std::string& path) {
  return internal::GuardJson<Alphabet>(
      path, [&] { return ParseManifestUnguarded(text, path); });
}

// A timing value for JSON: whole numbers as integers ("400", not "400.0"),
// others in their shortest form.
nlohmann::ordered_json TimingNumber(float value) {
  if (value == static_cast<float>(static_cast<long long>(value))) {
    return static_cast<long long>(value);
  }
  return internal::FloatToShortDouble(value);
}

std::string FormatManifest(const Alphabet& alphabet) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["name"] = alphabet.name;
  j["language"] = alphabet.language;
  j["handedness"] = std::string(HandednessName(alphabet.handedness));
  j["release_table"] = alphabet.release_table_file;
  nlohmann::ordered_json timing;
  for (const TimingField& f : kTimingFields) {
    timing[f.key] = TimingNumber(alphabet.timing.*(f.member));
  }
  nlohmann::ordered_json dof_speeds = nlohmann::ordered_json::object();
  for (int i = 0; i < kDofCount; ++i) {
    if (alphabet.timing.dof_speeds[i] > 0) {
      dof_speeds[std::string(GetDofInfo(i).name)] =
          TimingNumber(alphabet.timing.dof_speeds[i]);
    }
  }
  timing["dof_speeds"] = dof_speeds;
  j["timing"] = timing;
  nlohmann::ordered_json letters = nlohmann::ordered_json::array();
  for (const Letter& letter : alphabet.letters) {
    letters.push_back({{"letter", letter.name}, {"file", letter.file}});
  }
  j["letters"] = letters;
  return j.dump(2) + "\n";
}

Result<Alphabet> LoadAlphabet(const std::string& dir) {
  Result<Alphabet> result;
  const std::string manifest_path = JoinPath(dir, kManifestFileName);
  if (!IsDirectory(dir)) {
    result.problems.AddError(dir, 0, "no such alphabet folder");
    return result;
  }
  std::string text;
  if (!ReadFile(manifest_path, &text, &result.problems)) {
    return result;
  }
  result = ParseManifest(text, manifest_path);
  if (!result.value) return result;
  Alphabet& alphabet = *result.value;

  for (Letter& letter : alphabet.letters) {
    Result<Gesture> gesture =
        LoadGesture(JoinPath(dir, letter.file));
    result.problems.Append(gesture.problems);
    if (gesture.value) {
      letter.gesture = std::move(*gesture.value);
      letter.loaded = true;
    }
  }

  const std::string table_path =
      JoinPath(dir, alphabet.release_table_file);
  std::string table_text;
  Problems read_problems;
  if (!ReadFile(table_path, &table_text, &read_problems)) {
    result.problems.AddWarning(table_path, 0,
                               "no release table: every release is played");
  } else {
    std::vector<internal::ReleaseEntry> entries;
    internal::ParseReleaseEntries(table_text, table_path, &entries,
                                  &result.problems);
    // Letters match case-insensitively here as everywhere; the table keeps
    // the manifest's spelling of each name.
    std::map<std::string, std::string> canonical;
    for (const Letter& letter : alphabet.letters) {
      canonical.emplace(FoldForMatching(letter.name), letter.name);
    }
    for (const internal::ReleaseEntry& e : entries) {
      std::string names[2];
      bool known = true;
      for (int k = 0; k < 2; ++k) {
        const std::string& name = k == 0 ? e.from : e.to;
        const auto it = canonical.find(FoldForMatching(name));
        if (it == canonical.end()) {
          result.problems.AddWarning(table_path, e.line,
                                     "unknown letter '" + name + "'");
          known = false;
        } else {
          names[k] = it->second;
        }
      }
      if (known && e.skip) {
        alphabet.release_table.SetSkipped(names[0], names[1], true);
      }
    }
  }
  result.problems.Append(ValidateAlphabet(alphabet, dir));
  return result;
}

Problems ValidateAlphabet(const Alphabet& alphabet, const std::string& dir) {
  Problems problems;
  const std::string manifest_path = JoinPath(dir, kManifestFileName);
  if (alphabet.letters.empty()) {
    problems.AddWarning(manifest_path, 0, "the alphabet has no letters");
  }
  for (size_t i = 0; i < alphabet.letters.size(); ++i) {
    const Letter& a = alphabet.letters[i];
    if (!a.loaded) continue;
    for (size_t k = i + 1; k < alphabet.letters.size(); ++k) {
      const Letter& b = alphabet.letters[k];
      if (b.loaded && a.gesture == b.gesture) {
        problems.AddWarning(JoinPath(dir, b.file), 0,
                            "gesture of '" + b.name + "' is identical to '" +
                                a.name + "'");
      }
    }
  }
  return problems;
}

Problems SaveAlphabet(const std::string& dir, const Alphabet& alphabet,
                      SaveReport* report) {
  Problems problems;
  if (!IsDirectory(dir) && mkdir(dir.c_str(), 0755) != 0) {
    problems.AddError(dir, 0,
                      std::string("cannot create folder: ") + std::strerror(errno));
    return problems;
  }
  SaveReport local;
  auto count = [&](Problems p, bool written) {
    if (!p.HasErrors()) ++(written ? local.files_written : local.files_unchanged);
    problems.Append(p);
  };
  bool written = false;
  Problems p = WriteFileIfChanged(
      JoinPath(dir, kManifestFileName), FormatManifest(alphabet),
      &written);
  count(p, written);
  for (const Letter& letter : alphabet.letters) {
    if (!letter.loaded) continue;  // Never overwrite a file we could not read.
    if (!IsSafeFileName(letter.file)) {
      problems.AddError(dir, 0, "letter '" + letter.name + "': unsafe file name '" +
                                    letter.file + "'");
      continue;
    }
    p = SaveGesture(JoinPath(dir, letter.file), letter.gesture,
                    &written);
    count(p, written);
  }
  if (!IsSafeFileName(alphabet.release_table_file)) {
    problems.AddError(dir, 0, "unsafe release table file name '" +
                                  alphabet.release_table_file + "'");
  } else {
    p = SaveReleaseTable(JoinPath(dir, alphabet.release_table_file),
                         alphabet.release_table, &written);
    count(p, written);
  }
  if (report != nullptr) *report = local;
  return problems;
}

}  // namespace dactyl
