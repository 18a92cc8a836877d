// SPDX-License-Identifier: MIT
#include "dactyl/editor/session.h"

#include <algorithm>
#include <cstdlib>

#include "dactyl/editor/problem_list.h"
#include "dactyl/editor/text_diff.h"
#include "dactyl/editor/user_paths.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"

namespace dactyl::editor {
namespace {

constexpr float kAutosaveSeconds = 20;
constexpr size_t kMaxRecent = 8;

std::string RecentFile() { return UserConfigDir() + "/recent.txt"; }

}  // namespace

Session::Session(std::string recovery_root) : recovery_(std::move(recovery_root)) {}

void Session::LoadRecent() {
  recent_.clear();
  std::string text;
  Problems ignored;
  if (!ReadFile(RecentFile(), &text, &ignored)) return;
  size_t at = 0;
  while (at < text.size() && recent_.size() < kMaxRecent) {
    const size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? end : end - at);
    if (!line.empty()) recent_.push_back(line);
    if (end == std::string::npos) break;
    at = end + 1;
  }
}

void Session::SaveRecent() const {
  std::string text;
  for (const std::string& r : recent_) text += r + "\n";
  if (MakeDirs(UserConfigDir())) WriteFileIfChanged(RecentFile(), text, nullptr);
}

bool Session::Open(std::string dir, std::string* why) {  // A copy: `dir` may be in recent_.
  if (const std::string root = EnvironmentVariable("DACTYL_RECOVERY_DIR"); !root.empty()) {
    recovery_ = Recovery(root);
  }
  FileStamps stamps;
  Result<Alphabet> loaded = LoadAlphabet(dir, &stamps);
  if (!loaded.value && !doc_.dir().empty()) {
    // A folder that is missing or holds no readable manifest leaves the
    // open alphabet as it is.
    *why = loaded.problems.empty() ? dir : loaded.problems[0].ToString();
    return false;
  }
  Alphabet alphabet = loaded.value ? std::move(*loaded.value) : Alphabet{};
  Result<ReferenceImages> references = LoadReferenceImages(dir, &stamps[kReferencesFileName]);
  doc_ = Document(alphabet, dir, references.value.value_or(ReferenceImages{}));
  files_ = AlphabetFiles(doc_, std::move(stamps), references.value.has_value());
  disk_changes_.clear();
  history_ = History();
  // The checks of the whole alphabet are made again on every rebuild.
  file_problems_ = WithoutWholeAlphabetChecks(loaded.problems, doc_.alphabet(), dir);
  file_problems_.AppendAtMost(references.problems, kMaxProblemsPerFile);
  for (const LetterReference& r : references.value.value_or(ReferenceImages{})) {
    if (doc_.alphabet().FindLetter(r.letter) < 0) {
      file_problems_.AddWarning(JoinPath(dir, kReferencesFileName), 0,
                                "letter '" + r.letter +
                                    "' is not in the alphabet: its reference image is ignored "
                                    "(and left out when the references are next saved)");
    }
  }
  if (loaded.value) {
    LoadRecent();
    recent_.erase(std::remove(recent_.begin(), recent_.end(), dir), recent_.end());
    recent_.insert(recent_.begin(), dir);
    if (recent_.size() > kMaxRecent) recent_.resize(kMaxRecent);
    SaveRecent();
  }
  recovered_ = recovery_.Read(dir);
  recovered_references_ = recovery_.ReadReferences(dir);
  autosaved_at_ = -1;
  return true;
}

Problems Session::CreateAlphabet(const std::string& dir, bool copy) const {
  Problems problems;
  if (StatPath(JoinPath(dir, kManifestFileName)).exists) {
    problems.AddError(dir, 0, "already holds an alphabet; choose an empty folder");
    return problems;
  }
  Alphabet alphabet;
  if (copy) {
    alphabet = doc_.alphabet();
    alphabet.name = "Copy of " + alphabet.name;
  } else {
    alphabet.name = "New alphabet";
    alphabet.timing = doc_.alphabet().timing;
  }
  if (!MakeDirs(dir)) {
    problems.AddError(dir, 0, "cannot create the folder");
    return problems;
  }
  problems = SaveAlphabet(dir, alphabet);
  // A copy shows the same reference photos: their paths, relative to this
  // alphabet's folder, made relative to the new one.
  ReferenceImages references = copy ? doc_.References() : ReferenceImages{};
  if (!problems.HasErrors() && !references.empty()) {
    for (LetterReference& r : references) {
      r.reference.image =
          ReferenceImageRelativePath(dir, ReferenceImagePath(doc_.dir(), r.reference.image));
    }
    problems.Append(WriteFileIfChanged(JoinPath(dir, kReferencesFileName),
                                       FormatReferenceImages(references), nullptr));
  }
  return problems;
}

void Session::Changed() {
  ++changes_;
  if (on_change_) on_change_();
}

void Session::Execute(std::unique_ptr<Command> command) {
  history_.Execute(doc_, std::move(command));
  Changed();
}

bool Session::Undo(Command::Touched* touched) {
  if (!history_.Undo(doc_, touched)) return false;
  Changed();
  return true;
}

bool Session::Redo(Command::Touched* touched) {
  if (!history_.Redo(doc_, touched)) return false;
  Changed();
  return true;
}

bool Session::LetterDirty(LetterId id) const {
  const Letter* letter = doc_.FindLetter(id);
  return letter != nullptr && files_.LetterEdited(*letter);
}

Session::SaveResult Session::Save() {
  SaveResult result;
  const AlphabetFiles::Outcome out = files_.Save(doc_, false);
  if (!out.conflicts.empty()) {
    result.kind = SaveResult::Kind::kConflict;
    result.status = "Not saved yet: " + out.conflicts[0] + " changed on disk";
    return result;
  }
  std::string written;
  for (const std::string& f : out.written) written += (written.empty() ? "" : ", ") + f;
  if (out.problems.HasErrors()) {
    result.kind = SaveResult::Kind::kFailed;
    result.status = "Not all saved: " + out.problems[0].ToString() +
                    (written.empty() ? "" : " (written: " + written + ")");
    result.problems = out.problems;
    file_problems_.Append(out.problems);
    return result;
  }
  history_.MarkSaved();
  RemoveRecovery();
  result.status = written.empty() ? "Nothing changed to save" : "Saved " + written;
  return result;
}

bool Session::FindDiskChanges(bool at_save) {
  disk_changes_ = files_.ChangedOnDisk(doc_);
  disk_at_save_ = at_save && !disk_changes_.empty();
  return !disk_changes_.empty();
}

bool Session::ReloadFromDisk(const std::vector<std::string>& files) {
  FileStamps stamps;
  Result<Alphabet> disk = LoadAlphabet(doc_.dir(), &stamps);
  if (!disk.value) return false;
  const Result<ReferenceImages> references =
      LoadReferenceImages(doc_.dir(), &stamps[kReferencesFileName]);
  // A sidecar that no longer reads is not taken as "no references".
  std::vector<std::string> taken = files;
  if (!references.value) {
    taken.erase(std::remove(taken.begin(), taken.end(), kReferencesFileName), taken.end());
  }
  std::vector<std::unique_ptr<Command>> reload =
      files_.Reload(doc_, taken, *disk.value, references.value.value_or(ReferenceImages{}), stamps);
  if (!reload.empty()) {
    Execute(Composite(std::move(reload), "Reload from disk"));
    history_.Seal();
  }
  return true;
}

void Session::KeepMine(const std::vector<std::string>& files) { files_.KeepMine(doc_, files); }

std::string Session::DiskDiff(const std::vector<std::string>& files) const {
  std::string diff;
  for (const std::string& f : files) {
    diff += "=== " + f + " (- yours, + on disk)\n" +
            LineDiff(files_.OursText(doc_, f), files_.DiskText(doc_, f));
  }
  return diff;
}

void Session::Autosave(float dt) {
  static const float interval = [] {
    const char* env = std::getenv("DACTYL_AUTOSAVE_SECONDS");  // For tests.
    const float v = env ? std::strtof(env, nullptr) : 0.f;
    return v > 0 ? v : kAutosaveSeconds;
  }();
  since_autosave_ += dt;
  if (since_autosave_ < interval) return;
  since_autosave_ = 0;
  if (!dirty() || changes_ == autosaved_at_) return;
  if (!recovery_.Write(doc_.dir(), doc_.alphabet(), doc_.References()).HasErrors()) {
    autosaved_at_ = changes_;
  }
}

void Session::RestoreRecovery() {
  // The recovered state comes back as ordinary, undoable edits.
  const Alphabet& r = *recovered_;
  for (const Letter& letter : r.letters) {
    const int i = doc_.alphabet().FindLetter(letter.name);
    if (i < 0) {
      Execute(AddLetter(doc_.letter_count(), letter));
    } else if (doc_.alphabet().letters[i].gesture != letter.gesture) {
      Execute(ReplaceGesture(doc_.IdAt(i), doc_.alphabet().letters[i].gesture, letter.gesture,
                             "Restore " + letter.name));
    }
    history_.Seal();
  }
  for (int i = doc_.letter_count() - 1; i >= 0; --i) {
    if (r.FindLetter(doc_.alphabet().letters[i].name) < 0) {
      Execute(DeleteLetter(doc_, doc_.IdAt(i)));
      history_.Seal();
    }
  }
  if (!SameSettings(doc_.alphabet(), r)) {
    Execute(ReplaceSettings(doc_, r, "Restore the alphabet settings"));
    history_.Seal();
  }
  if (recovered_references_) {  // Each letter's reference image as it was.
    for (int i = 0; i < doc_.letter_count(); ++i) {
      const LetterId id = doc_.IdAt(i);
      const std::string& name = doc_.alphabet().letters[i].name;
      std::optional<ReferenceImage> was;
      for (const LetterReference& ref : *recovered_references_) {
        if (ref.letter == name) was = ref.reference;
      }
      const ReferenceImage* now = doc_.Reference(id);
      if ((now == nullptr) != !was || (now != nullptr && *now != *was)) {
        Execute(SetReference(id, now ? std::optional<ReferenceImage>(*now) : std::nullopt, was,
                             "Restore the reference image of " + name));
        history_.Seal();
      }
    }
  }
  const ReleaseTable current = doc_.alphabet().release_table;
  if (current != r.release_table) {
    Execute(ReplaceReleaseTable(current, r.release_table, "Restore the release table"));
  }
  history_.Seal();
  recovered_.reset();
  recovered_references_.reset();
}

}  // namespace dactyl::editor
