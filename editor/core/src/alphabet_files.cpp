// SPDX-License-Identifier: MIT
#include "dactyl/editor/alphabet_files.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "dactyl/io/gesture_io.h"
#include "dactyl/io/platform.h"
#include "dactyl/io/release_table_io.h"

namespace dactyl::editor {
namespace {

// The manifest's part of `alphabet`: everything but the gestures.
Alphabet ManifestOf(const Alphabet& alphabet) {
  Alphabet manifest = alphabet;
  for (Letter& letter : manifest.letters) letter.gesture = Gesture{};
  return manifest;
}

}  // namespace

AlphabetFiles::AlphabetFiles(const Document& doc, FileStamps stamps, bool references_readable)
    : manifest_(ManifestOf(doc.alphabet())),
      table_(doc.alphabet().release_table),
      references_(doc.References()),
      references_readable_(references_readable),
      stamps_(std::move(stamps)) {
  for (int i = 0; i < doc.letter_count(); ++i) {
    const Letter& letter = doc.alphabet().letters[i];
    files_by_id_[doc.IdAt(i)] = letter.file;
    if (letter.loaded) gestures_[letter.file] = letter.gesture;
  }
}

std::optional<std::string> AlphabetFiles::BaseContent(const std::string& file) const {
  if (file == kManifestFileName) return FormatManifest(manifest_);
  if (file == manifest_.release_table_file) return FormatReleaseTable(table_);
  if (file == kReferencesFileName) return FormatReferenceImages(references_);
  const auto it = gestures_.find(file);
  if (it != gestures_.end()) return FormatGesture(it->second);
  return std::nullopt;
}

std::optional<std::string> AlphabetFiles::OurContent(const Document& doc,
                                                     const std::string& file) const {
  const Alphabet& alphabet = doc.alphabet();
  if (file == kManifestFileName) return FormatManifest(alphabet);
  if (file == alphabet.release_table_file) {
    if (alphabet.release_table_read_only) return std::nullopt;
    return FormatReleaseTable(alphabet.release_table);
  }
  if (file == kReferencesFileName) {
    const ReferenceImages ours = doc.References();
    // No sidecar is made for an alphabet that never had a reference.
    if (!references_readable_ || (ours.empty() && references_.empty())) return std::nullopt;
    return FormatReferenceImages(ours);
  }
  for (const Letter& letter : alphabet.letters) {
    if (letter.file == file) {
      if (!letter.loaded) return std::nullopt;  // Never over a file we could not read.
      return FormatGesture(letter.gesture);
    }
  }
  return std::nullopt;
}

bool AlphabetFiles::ChangedOnDisk(const std::string& dir, const std::string& file) const {
  const FileStamp now = StampFile(JoinPath(dir, file));
  const auto it = stamps_.find(file);
  // A file the editor never read must not be there yet.
  if (it == stamps_.end()) return now.exists;
  return now != it->second;
}

std::vector<AlphabetFiles::Change> AlphabetFiles::Plan(const Document& doc) const {
  std::vector<Change> plan;
  const Alphabet& alphabet = doc.alphabet();
  auto consider = [&](const std::string& file) {
    const std::optional<std::string> ours = OurContent(doc, file);
    if (!ours || ours == BaseContent(file)) return;
    plan.push_back({file, *ours, false, ChangedOnDisk(doc.dir(), file)});
  };
  // Letters and the table first, the manifest last (see the header).
  for (const Letter& letter : alphabet.letters) consider(letter.file);
  consider(alphabet.release_table_file);
  consider(kReferencesFileName);
  consider(kManifestFileName);
  // A renamed letter's old file goes, unless something else uses it now
  // or another program changed it.
  for (int i = 0; i < doc.letter_count(); ++i) {
    const auto old = files_by_id_.find(doc.IdAt(i));
    if (old == files_by_id_.end() || old->second == alphabet.letters[i].file) continue;
    const std::string& file = old->second;
    const bool used = file == kManifestFileName || file == alphabet.release_table_file ||
                      std::any_of(alphabet.letters.begin(), alphabet.letters.end(),
                                  [&](const Letter& l) { return l.file == file; });
    if (!used && gestures_.count(file) && stamps_.count(file) && !ChangedOnDisk(doc.dir(), file)) {
      plan.push_back({file, "", true, false});
    }
  }
  return plan;
}

void AlphabetFiles::Wrote(const Document& doc, const std::string& file,
                          const std::string& content) {
  const Alphabet& alphabet = doc.alphabet();
  stamps_[file] = StampOf(content);
  if (file == kManifestFileName) {
    manifest_ = ManifestOf(alphabet);
    files_by_id_.clear();
    for (int i = 0; i < doc.letter_count(); ++i) {
      files_by_id_[doc.IdAt(i)] = alphabet.letters[i].file;
    }
  } else if (file == alphabet.release_table_file) {
    table_ = alphabet.release_table;
  } else if (file == kReferencesFileName) {
    references_ = doc.References();
  } else {
    for (const Letter& letter : alphabet.letters) {
      if (letter.file == file) gestures_[file] = letter.gesture;
    }
  }
}

AlphabetFiles::Outcome AlphabetFiles::Save(const Document& doc, bool overwrite) {
  Outcome outcome;
  outcome.problems = CheckFileRoles(doc.alphabet(), doc.dir());
  if (outcome.problems.HasErrors()) return outcome;
  if (doc.alphabet().release_table_read_only && doc.alphabet().release_table != table_) {
    outcome.problems.AddError(JoinPath(doc.dir(), doc.alphabet().release_table_file), 0,
                              "not written: the release table could not be read when "
                              "the alphabet was opened");
  }
  if (!references_readable_ && doc.References() != references_) {
    outcome.problems.AddError(JoinPath(doc.dir(), kReferencesFileName), 0,
                              "not written: the reference images could not be read when the "
                              "alphabet was opened (mend or remove the file, then open it again)");
  }
  const std::vector<Change> plan = Plan(doc);
  if (!overwrite) {
    for (const Change& c : plan) {
      if (c.changed_on_disk) outcome.conflicts.push_back(c.file);
    }
    if (!outcome.conflicts.empty()) return outcome;
  }
  bool letters_ok = true;
  for (const Change& c : plan) {
    const std::string path = JoinPath(doc.dir(), c.file);
    if (c.remove) {
      if (!letters_ok) continue;
      if (RemoveFile(path)) {
        stamps_.erase(c.file);
        gestures_.erase(c.file);
        outcome.written.push_back(c.file);
      } else {
        outcome.problems.AddWarning(
            path, 0, std::string("the renamed letter's old file stays: ") + std::strerror(errno));
      }
      continue;
    }
    if (c.file == kManifestFileName && !letters_ok) {
      outcome.problems.AddError(path, 0,
                                "not written, since a letter's file or the release table "
                                "was not: the manifest keeps listing what is on disk");
      continue;
    }
    const Problems p = WriteFileAtomic(path, c.content);
    if (p.HasErrors()) {
      outcome.problems.Append(p);
      letters_ok = false;
      continue;
    }
    Wrote(doc, c.file, c.content);
    outcome.written.push_back(c.file);
  }
  return outcome;
}

std::vector<AlphabetFiles::External> AlphabetFiles::ChangedOnDisk(const Document& doc) const {
  std::vector<External> changed;
  std::vector<std::string> edited;
  for (const Change& c : Plan(doc)) edited.push_back(c.file);
  for (const auto& [file, stamp] : stamps_) {
    if (StampFile(JoinPath(doc.dir(), file)) == stamp) continue;
    changed.push_back({file, std::find(edited.begin(), edited.end(), file) != edited.end()});
  }
  return changed;
}

void AlphabetFiles::KeepMine(const Document& doc, const std::vector<std::string>& files) {
  // The stamps only: what the files held (and so what counts as the
  // author's change) stays as it was.
  for (const std::string& file : files) stamps_[file] = StampFile(JoinPath(doc.dir(), file));
}

std::vector<std::unique_ptr<Command>> AlphabetFiles::Reload(const Document& doc,
                                                            const std::vector<std::string>& files,
                                                            const Alphabet& disk,
                                                            const ReferenceImages& disk_references,
                                                            const FileStamps& stamps) {
  // Each command is made against the document as the ones before it leave
  // it, so that indices and undo values stay right.
  Document scratch = doc;
  std::vector<std::unique_ptr<Command>> commands;
  auto add = [&](std::unique_ptr<Command> c) {
    c->Do(scratch);
    commands.push_back(std::move(c));
  };
  for (const std::string& file : files) {
    const auto stamp = stamps.find(file);
    if (file == kManifestFileName) {
      add(ReplaceSettings(scratch, disk, "Reload settings"));
      for (int i = scratch.letter_count() - 1; i >= 0; --i) {
        if (disk.FindLetter(scratch.alphabet().letters[i].name) < 0) {
          add(DeleteLetter(scratch, scratch.IdAt(i)));
        }
      }
      for (size_t i = 0; i < disk.letters.size(); ++i) {
        if (scratch.alphabet().FindLetter(disk.letters[i].name) < 0) {
          add(AddLetter(static_cast<int>(i), disk.letters[i]));
          if (disk.letters[i].loaded) gestures_[disk.letters[i].file] = disk.letters[i].gesture;
          if (stamps.count(disk.letters[i].file)) {
            stamps_[disk.letters[i].file] = stamps.at(disk.letters[i].file);
          }
        }
      }
      manifest_ = ManifestOf(disk);
      files_by_id_.clear();
      for (int i = 0; i < scratch.letter_count(); ++i) {
        files_by_id_[scratch.IdAt(i)] = scratch.alphabet().letters[i].file;
      }
    } else if (file == scratch.alphabet().release_table_file) {
      add(ReplaceReleaseTable(scratch.alphabet().release_table, disk.release_table,
                              "Reload release table"));
      table_ = disk.release_table;
    } else if (file == kReferencesFileName) {
      const Document theirs(scratch.alphabet(), scratch.dir(), disk_references);
      for (int i = 0; i < scratch.letter_count(); ++i) {
        const ReferenceImage* ours = scratch.Reference(scratch.IdAt(i));
        const ReferenceImage* disk_one = theirs.Reference(theirs.IdAt(i));
        if ((ours == nullptr) == (disk_one == nullptr) && (ours == nullptr || *ours == *disk_one)) {
          continue;
        }
        const auto value = [](const ReferenceImage* r) {
          return r ? std::optional<ReferenceImage>(*r) : std::nullopt;
        };
        add(SetReference(scratch.IdAt(i), value(ours), value(disk_one), "Reload reference images"));
      }
      references_ = scratch.References();
      references_readable_ = true;
    } else {
      const int ours = [&] {
        for (int i = 0; i < scratch.letter_count(); ++i) {
          if (scratch.alphabet().letters[i].file == file) return i;
        }
        return -1;
      }();
      const auto theirs = std::find_if(disk.letters.begin(), disk.letters.end(),
                                       [&](const Letter& l) { return l.file == file; });
      if (ours < 0 || theirs == disk.letters.end() || !theirs->loaded) continue;
      add(ReplaceGesture(scratch.IdAt(ours), scratch.alphabet().letters[ours].gesture,
                         theirs->gesture, "Reload " + file));
      gestures_[file] = theirs->gesture;
    }
    if (stamp != stamps.end()) {
      stamps_[file] = stamp->second;
    } else {
      stamps_.erase(file);
    }
  }
  return commands;
}

std::string AlphabetFiles::OursText(const Document& doc, const std::string& file) const {
  std::optional<std::string> ours = OurContent(doc, file);
  if (!ours) ours = BaseContent(file);
  return ours.value_or("");
}

std::string AlphabetFiles::DiskText(const Document& doc, const std::string& file) const {
  std::string text;
  Problems problems;
  bool missing = false;
  if (!ReadFile(JoinPath(doc.dir(), file), &text, &problems, kMaxFileBytes, &missing)) {
    return missing ? "" : problems.ToString();
  }
  return text;
}

bool AlphabetFiles::LetterEdited(const Letter& letter) const {
  const auto it = gestures_.find(letter.file);
  if (it == gestures_.end()) return letter.loaded;
  if (it->second != letter.gesture) return true;
  return manifest_.FindLetter(letter.name) < 0 ||
         manifest_.letters[manifest_.FindLetter(letter.name)].file != letter.file;
}

}  // namespace dactyl::editor
