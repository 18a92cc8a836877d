// SPDX-License-Identifier: MIT
#include "dactyl/io/alphabet_io.h"

#include <cerrno>
#include <cstring>
#include <map>
#include <set>

#include "dactyl/io/file_util.h"
#include "dactyl/io/gesture_io.h"
#include "dactyl/io/platform.h"
#include "dactyl/io/release_table_io.h"
#include "dactyl/motion/speller.h"
#include "io/json_util.h"
#include "io/number_format.h"
#include "io/release_table_entries.h"

namespace dactyl {
namespace {

using internal::JsonLines;
using nlohmann::json;

constexpr const char* kFormat = "dactyl-alphabet";
constexpr int kVersion = 1;

// A DOF's own speed, in its unit (deg/s or cm/s) per second.
constexpr double kMinDofSpeed = 0.1, kMaxDofSpeed = 1e5;

}  // namespace

// The timing settings by manifest key, with the range each must lie in:
// wide enough for any real signing, narrow enough that every duration the
// speller makes stays finite and playable (docs/file-formats.md).
const std::array<TimingField, kTimingFieldCount>& TimingFields() {
  static constexpr std::array<TimingField, kTimingFieldCount> kFields = {{
      {"rotation_speed", "Rotation speed", &TimingSettings::rotation_speed, 1, 1e5, "deg/s"},
      {"translation_speed", "Translation speed", &TimingSettings::translation_speed, 0.1, 1e5,
       "cm/s"},
      {"min_transition", "Shortest transition", &TimingSettings::min_transition, 0, 10, "s"},
      {"hold", "Hold", &TimingSettings::hold, 0, 10, "s"},
      {"word_end_hold_factor", "Word-final hold", &TimingSettings::word_end_hold_factor, 0.1, 10,
       "x hold"},
      {"word_pause", "Pause between words", &TimingSettings::word_pause, 0, 10, "s"},
      {"clause_pause", "Pause at , ; :", &TimingSettings::clause_pause, 0, 10, "s"},
      {"sentence_pause", "Pause at . ! ?", &TimingSettings::sentence_pause, 0, 10, "s"},
      {"double_letter_slide", "Doubled letter slide", &TimingSettings::double_letter_slide, 0, 20,
       "cm"},
  }};
  return kFields;
}

namespace {

std::string RangeText(double lo, double hi, const char* unit) {
  auto number = [](double v) {
    return v == static_cast<double>(static_cast<long long>(v))
               ? std::to_string(static_cast<long long>(v))
               : internal::FormatFloat(float(v));
  };
  return "a number from " + number(lo) + " to " + number(hi) + " (" + unit + ")";
}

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
        } else if (!internal::GetNumber(speed, &v) || v < kMinDofSpeed || v > kMaxDofSpeed) {
          problems->AddError(
              path, lines.Of(dof_name),
              "dof_speeds: '" + dof_name + "' must be " +
                  RangeText(kMinDofSpeed, kMaxDofSpeed,
                            GetDofInfo(*dof).unit == DofUnit::kCentimetres ? "cm/s" : "deg/s"));
        } else {
          timing->dof_speeds[*dof] = static_cast<float>(v);
        }
      }
      continue;
    }
    const TimingField* field = nullptr;
    for (const TimingField& f : TimingFields()) {
      if (key == f.key) field = &f;
    }
    if (field == nullptr) {
      problems->AddWarning(path, key_line, "timing: unknown setting '" + key + "' ignored");
      continue;
    }
    double v = 0;
    const bool number = internal::GetNumber(value, &v);
    if (!number || v < field->lo || v > field->hi) {
      problems->AddError(
          path, key_line,
          "timing: '" + key + "' must be " + RangeText(field->lo, field->hi, field->unit));
      continue;
    }
    timing->*(field->member) = static_cast<float>(v);
  }
}

// `file` with ASCII letters lowered: file names that Windows and macOS
// would take for one.
std::string FoldFileName(std::string_view file) {
  std::string folded(file);
  for (char& c : folded) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return folded;
}

bool SameFileName(std::string_view a, std::string_view b) {
  return FoldFileName(a) == FoldFileName(b);
}

// The role `file` already plays in `alphabet` besides letters[self]'s
// gesture ("the manifest", "the release table", "letter B's file"), or "".
std::string RoleOf(const Alphabet& alphabet, std::string_view file, int self) {
  if (SameFileName(file, kManifestFileName)) return "the manifest's file";
  if (SameFileName(file, alphabet.release_table_file)) return "the release table's file";
  for (size_t i = 0; i < alphabet.letters.size(); ++i) {
    if (static_cast<int>(i) != self && SameFileName(file, alphabet.letters[i].file)) {
      return "letter " + alphabet.letters[i].name + "'s file";
    }
  }
  return "";
}

void ParseLetters(const json& j, const std::string& path, const JsonLines& lines,
                  Alphabet* alphabet, Problems* problems) {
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
    if (!entry.is_object() || !entry.contains("letter") || !entry["letter"].is_string() ||
        entry["letter"].get<std::string>().empty()) {
      problems->AddError(
          path, line, "letter " + std::to_string(index) + ": needs a non-empty \"letter\" string");
      continue;
    }
    Letter letter;
    letter.name = entry["letter"].get<std::string>();
    letter.file = letter.name + ".xml";
    if (entry.contains("file")) {
      if (!entry["file"].is_string()) {
        problems->AddError(path, line, "letter '" + letter.name + "': \"file\" must be a string");
        continue;
      }
      letter.file = entry["file"].get<std::string>();
    }
    if (HasControlCharacter(letter.name)) {
      problems->AddError(
          path, line, "letter " + std::to_string(index) + ": the name holds a control character");
      continue;
    }
    if (!IsSafeFileName(letter.file)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "': file name '" + letter.file +
                             "' must be a plain name inside the alphabet folder");
      continue;
    }
    if (SameFileName(letter.file, kManifestFileName) ||
        SameFileName(letter.file, alphabet->release_table_file)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "': file '" + letter.file + "' is " +
                             RoleOf(*alphabet, letter.file, -1) + "; give the letter another file");
      continue;
    }
    if (IsReservedOnWindows(letter.file)) {
      problems->AddWarning(path, line,
                           "letter '" + letter.name + "': file name '" + letter.file +
                               "' cannot be used on Windows");
    }
    const std::string folded = FoldForMatching(letter.name);
    if (seen_names.count(folded)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "' is listed twice (also line " +
                             std::to_string(seen_names[folded]) +
                             "; letters match case-insensitively)");
      continue;
    }
    const std::string folded_file = FoldFileName(letter.file);
    if (seen_files.count(folded_file)) {
      problems->AddError(path, line,
                         "letter '" + letter.name + "': file '" + letter.file +
                             "' is already used (line " + std::to_string(seen_files[folded_file]) +
                             ")");
      continue;
    }
    seen_names[folded] = line;
    seen_files[folded_file] = line;
    alphabet->letters.push_back(std::move(letter));
  }
}

bool ReadString(const json& manifest, const char* key, const std::string& path,
                const JsonLines& lines, std::string* out, Problems* problems) {
  if (!manifest.contains(key)) return false;
  if (!manifest[key].is_string()) {
    problems->AddError(path, lines.Of(key), std::string("'") + key + "' must be a string");
    return false;
  }
  *out = manifest[key].get<std::string>();
  return true;
}

bool IsDirectory(const std::string& path) { return StatPath(path).is_folder; }

}  // namespace

bool HasControlCharacter(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) return true;
    // U+0080..U+009F are C2 80..C2 9F in UTF-8.
    if (c == 0xC2 && i + 1 < text.size()) {
      const unsigned char next = static_cast<unsigned char>(text[i + 1]);
      if (next >= 0x80 && next <= 0x9F) return true;
    }
  }
  return false;
}

bool IsReservedOnWindows(std::string_view file) {
  if (file.empty()) return false;
  if (file.back() == '.' || file.back() == ' ') return true;
  if (file.find_first_of("<>:\"|?*") != std::string_view::npos) return true;
  std::string stem = FoldFileName(file.substr(0, file.find('.')));
  while (!stem.empty() && stem.back() == ' ') stem.pop_back();
  static const std::set<std::string> kDevices = {"con", "prn", "aux", "nul"};
  if (kDevices.count(stem)) return true;
  return stem.size() == 4 && (stem.compare(0, 3, "com") == 0 || stem.compare(0, 3, "lpt") == 0) &&
         stem[3] >= '1' && stem[3] <= '9';
}

bool IsSafeFileName(std::string_view file) {
  return !file.empty() && file != "." && file != ".." && file.find('/') == std::string_view::npos &&
         file.find('\\') == std::string_view::npos && file.find('\0') == std::string_view::npos;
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
  if (!ReadString(manifest, "format", path, lines, &format, &problems) || format != kFormat) {
    problems.AddError(path, lines.Of("format"),
                      std::string("'format' must be \"") + kFormat + "\"");
    return result;
  }
  double version = 0;
  if (!manifest.contains("version") || !internal::GetNumber(manifest["version"], &version) ||
      version < 1) {
    problems.AddError(path, lines.Of("version"), "'version' must be a positive integer");
    return result;
  }
  if (version > kVersion) {
    problems.AddError(path, lines.Of("version"),
                      "version " + internal::FormatFloat(float(version)) +
                          " is newer than this program reads (" + std::to_string(kVersion) + ")");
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
                        "'handedness' must be \"right\" or \"left\", not '" + handedness + "'");
    }
  }
  if (ReadString(manifest, "release_table", path, lines, &alphabet.release_table_file, &problems) &&
      !IsSafeFileName(alphabet.release_table_file)) {
    problems.AddError(path, lines.Of("release_table"),
                      "release table file '" + alphabet.release_table_file +
                          "' must be a plain name inside the alphabet folder");
    alphabet.release_table_file = "release.xml";
  }
  if (SameFileName(alphabet.release_table_file, kManifestFileName)) {
    problems.AddError(path, lines.Of("release_table"),
                      "release table file '" + alphabet.release_table_file +
                          "' is the manifest's own file; name another file");
    alphabet.release_table_read_only = true;
  }
  if (manifest.contains("timing")) {
    ParseTiming(manifest["timing"], path, lines, &alphabet.timing, &problems);
  }
  if (!manifest.contains("letters")) {
    problems.AddError(path, 1, "missing 'letters'");
  } else {
    ParseLetters(manifest["letters"], path, lines, &alphabet, &problems);
  }
  static const std::set<std::string> kKnown = {"format",     "version",       "name",   "language",
                                               "handedness", "release_table", "timing", "letters"};
  for (const auto& [key, value] : manifest.items()) {
    if (!kKnown.count(key)) {
      problems.AddWarning(path, lines.Of(key), "unknown key '" + key + "' ignored");
    }
  }
  result.value = std::move(alphabet);
  return result;
}

Result<Alphabet> ParseManifest(std::string_view text, const std::string& path) {
  return internal::GuardJson<Alphabet>(path, [&] { return ParseManifestUnguarded(text, path); });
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
  for (const TimingField& f : TimingFields()) {
    timing[f.key] = TimingNumber(alphabet.timing.*(f.member));
  }
  nlohmann::ordered_json dof_speeds = nlohmann::ordered_json::object();
  for (int i = 0; i < kDofCount; ++i) {
    if (alphabet.timing.dof_speeds[i] > 0) {
      dof_speeds[std::string(GetDofInfo(i).name)] = TimingNumber(alphabet.timing.dof_speeds[i]);
    }
  }
  timing["dof_speeds"] = dof_speeds;
  j["timing"] = timing;
  nlohmann::ordered_json letters = nlohmann::ordered_json::array();
  for (const Letter& letter : alphabet.letters) {
    letters.push_back({{"letter", letter.name}, {"file", letter.file}});
  }
  j["letters"] = letters;
  // Names are UTF-8 wherever they come from; should one not be, it is
  // written with U+FFFD rather than thrown on.
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Result<Alphabet> LoadAlphabet(const std::string& dir, FileStamps* stamps) {
  Result<Alphabet> result;
  const std::string manifest_path = JoinPath(dir, kManifestFileName);
  if (!IsDirectory(dir)) {
    result.problems.AddError(dir, 0, "no such alphabet folder");
    return result;
  }
  if (stamps != nullptr) stamps->clear();
  auto stamp = [&](const std::string& file, const FileStamp& s) {
    if (stamps != nullptr) (*stamps)[file] = s;
  };
  std::string text;
  if (!ReadFile(manifest_path, &text, &result.problems, kMaxManifestBytes)) {
    return result;
  }
  stamp(kManifestFileName, StampOf(text));
  result = ParseManifest(text, manifest_path);
  if (!result.value) return result;
  Alphabet& alphabet = *result.value;

  for (Letter& letter : alphabet.letters) {
    const std::string path = JoinPath(dir, letter.file);
    std::string xml;
    if (!ReadFile(path, &xml, &result.problems, kMaxGestureFileBytes)) continue;
    stamp(letter.file, StampOf(xml));
    Result<Gesture> gesture = ParseGesture(xml, path);
    result.problems.AppendAtMost(gesture.problems, kMaxProblemsPerFile);
    if (gesture.value) {
      letter.gesture = std::move(*gesture.value);
      letter.loaded = true;
    }
  }

  const std::string table_path = JoinPath(dir, alphabet.release_table_file);
  std::string table_text;
  bool missing = false;
  Problems table_problems;
  if (alphabet.release_table_read_only) {
    // Its name is another file's (reported by ParseManifest).
  } else if (!ReadFile(table_path, &table_text, &table_problems, kMaxReleaseTableBytes, &missing)) {
    if (missing) {
      stamp(alphabet.release_table_file, FileStamp{});
      result.problems.AddWarning(table_path, 0, "no release table: every release is played");
    } else {
      for (const Problem& p : table_problems) {
        result.problems.AddError(p.path, p.line,
                                 "release table: " + p.message +
                                     "; every release is played and nothing will write "
                                     "over the file");
      }
      table_problems = {};
      alphabet.release_table_read_only = true;
    }
  } else {
    stamp(alphabet.release_table_file, StampOf(table_text));
    std::vector<internal::ReleaseEntry> entries;
    if (!internal::ParseReleaseEntries(table_text, table_path, &entries, &table_problems)) {
      // Not even its XML reads: writing would lose whatever it holds.
      alphabet.release_table_read_only = true;
    }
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
          table_problems.AddWarning(table_path, e.line,
                                    "unknown letter '" + name.substr(0, 64) + "'");
          known = false;
        } else {
          names[k] = it->second;
        }
      }
      if (known) internal::ApplyReleaseEntry(e, names[0], names[1], &alphabet.release_table);
    }
  }
  result.problems.AppendAtMost(table_problems, kMaxProblemsPerFile);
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
                            "gesture of '" + b.name + "' is identical to '" + a.name + "'");
      }
    }
  }
  return problems;
}

Problems CheckFileRoles(const Alphabet& alphabet, const std::string& dir) {
  Problems problems;
  const std::string manifest_path = JoinPath(dir, kManifestFileName);
  if (!IsSafeFileName(alphabet.release_table_file)) {
    problems.AddError(manifest_path, 0,
                      "unsafe release table file name '" + alphabet.release_table_file + "'");
  } else if (SameFileName(alphabet.release_table_file, kManifestFileName)) {
    problems.AddError(manifest_path, 0,
                      "the release table's file '" + alphabet.release_table_file +
                          "' is the manifest's own file");
  }
  // Names and files counted once; LetterProblem (which looks at every
  // letter) only says what is wrong with a letter found wrong, so that a
  // save of thousands of letters stays linear.
  std::map<std::string, int> names, files;  // Folded, with how many letters have each.
  std::vector<std::string> folded_names, folded_files;
  for (const Letter& letter : alphabet.letters) {
    folded_names.push_back(FoldForMatching(letter.name));
    folded_files.push_back(FoldFileName(letter.file));
    ++names[folded_names.back()];
    ++files[folded_files.back()];
  }
  for (size_t i = 0; i < alphabet.letters.size(); ++i) {
    const Letter& letter = alphabet.letters[i];
    const bool shared = names[folded_names[i]] > 1 || files[folded_files[i]] > 1;
    if (!shared && !letter.name.empty() && !HasControlCharacter(letter.name) &&
        IsSafeFileName(letter.file) && !SameFileName(letter.file, kManifestFileName) &&
        !SameFileName(letter.file, alphabet.release_table_file)) {
      continue;
    }
    const std::string problem =
        LetterProblem(alphabet, letter.name, letter.file, static_cast<int>(i));
    if (!problem.empty()) problems.AddError(manifest_path, 0, problem);
  }
  return problems;
}

std::string LetterProblem(const Alphabet& alphabet, std::string_view name, std::string_view file,
                          int self) {
  const std::string shown(name.substr(0, 64));
  if (name.empty()) return "a letter needs a name (one or more characters)";
  if (HasControlCharacter(name)) return "a letter name cannot hold a control character";
  if (!IsSafeFileName(file)) {
    return "letter '" + shown + "': file name '" + std::string(file) +
           "' must be a plain name inside the alphabet folder (no / or \\)";
  }
  const std::string folded = FoldForMatching(name);
  for (size_t i = 0; i < alphabet.letters.size(); ++i) {
    if (static_cast<int>(i) != self && FoldForMatching(alphabet.letters[i].name) == folded) {
      return "the alphabet already has " + alphabet.letters[i].name +
             " (letters match case-insensitively)";
    }
  }
  const std::string role = RoleOf(alphabet, file, self);
  if (!role.empty()) {
    return "letter '" + shown + "': file '" + std::string(file) + "' is " + role;
  }
  return "";
}

Problems SaveAlphabetReleaseTable(const std::string& dir, const Alphabet& alphabet, bool* written) {
  if (written != nullptr) *written = false;
  Problems problems = CheckFileRoles(alphabet, dir);
  if (problems.HasErrors()) return problems;
  const std::string path = JoinPath(dir, alphabet.release_table_file);
  if (alphabet.release_table_read_only) {
    problems.AddError(path, 0,
                      "not written: the release table could not be read when the "
                      "alphabet was loaded");
    return problems;
  }
  return SaveReleaseTable(path, alphabet.release_table, written);
}

Problems SaveAlphabet(const std::string& dir, const Alphabet& alphabet, SaveReport* report) {
  Problems problems = CheckFileRoles(alphabet, dir);
  if (problems.HasErrors()) return problems;
  if (!IsDirectory(dir) && !MakeFolder(dir)) {
    problems.AddError(dir, 0, std::string("cannot create folder: ") + std::strerror(errno));
    return problems;
  }
  SaveReport local;
  auto count = [&](Problems p, bool written) {
    if (!p.HasErrors()) ++(written ? local.files_written : local.files_unchanged);
    problems.Append(p);
  };
  bool written = false;
  Problems p =
      WriteFileIfChanged(JoinPath(dir, kManifestFileName), FormatManifest(alphabet), &written);
  count(p, written);
  for (const Letter& letter : alphabet.letters) {
    if (!letter.loaded) continue;  // Never overwrite a file we could not read.
    p = SaveGesture(JoinPath(dir, letter.file), letter.gesture, &written);
    count(p, written);
  }
  p = SaveAlphabetReleaseTable(dir, alphabet, &written);
  count(p, written);
  if (report != nullptr) *report = local;
  return problems;
}

}  // namespace dactyl
