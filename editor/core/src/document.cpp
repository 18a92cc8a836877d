// SPDX-License-Identifier: MIT
#include "dactyl/editor/document.h"

#include <algorithm>

namespace dactyl::editor {

Document::Document(Alphabet alphabet, std::string dir, const ReferenceImages& references)
    : alphabet_(std::move(alphabet)), dir_(std::move(dir)) {
  for (size_t i = 0; i < alphabet_.letters.size(); ++i) ids_.push_back(next_id_++);
  for (const LetterReference& r : references) {
    const int i = alphabet_.FindLetter(r.letter);
    if (i >= 0) SetReference(ids_[i], &r.reference);
  }
}

int Document::IndexOf(LetterId id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  return it == ids_.end() ? -1 : static_cast<int>(it - ids_.begin());
}

Letter* Document::FindLetter(LetterId id) {
  const int i = IndexOf(id);
  return i < 0 ? nullptr : &alphabet_.letters[i];
}

const Letter* Document::FindLetter(LetterId id) const {
  const int i = IndexOf(id);
  return i < 0 ? nullptr : &alphabet_.letters[i];
}

bool Document::SetGesture(LetterId id, const Gesture& gesture) {
  Letter* letter = FindLetter(id);
  if (letter == nullptr) return false;
  letter->gesture = gesture;
  letter->loaded = true;
  return true;
}

bool Document::SetPhaseValue(LetterId id, int phase, int dof, float value) {
  Letter* letter = FindLetter(id);
  if (letter == nullptr || phase < 0 || phase >= static_cast<int>(letter->gesture.phases.size()) ||
      dof < 0 || dof >= kDofCount) {
    return false;
  }
  // A typed value past the DOF's limits is taken as the limit: no value
  // that the files refuse ever reaches them.
  const DofInfo& info = GetDofInfo(dof);
  letter->gesture.phases[phase][dof] = std::clamp(value, info.min, info.max);
  return true;
}

LetterId Document::InsertLetter(int index, Letter letter, LetterId id) {
  index = std::clamp(index, 0, letter_count());
  if (id < 0) id = next_id_;
  next_id_ = std::max(next_id_, id + 1);
  alphabet_.letters.insert(alphabet_.letters.begin() + index, std::move(letter));
  ids_.insert(ids_.begin() + index, id);
  return id;
}

bool Document::RemoveLetter(LetterId id) {
  const int i = IndexOf(id);
  if (i < 0) return false;
  alphabet_.letters.erase(alphabet_.letters.begin() + i);
  ids_.erase(ids_.begin() + i);
  return true;
}

bool Document::RenameLetter(LetterId id, const std::string& name, const std::string& file) {
  Letter* letter = FindLetter(id);
  if (letter == nullptr) return false;
  letter->name = name;
  letter->file = file;
  return true;
}

void Document::SetReleaseEntry(const std::string& from, const std::string& to,
                               const ReleaseTable::Entry& entry) {
  alphabet_.release_table.Set(from, to, entry);
}

void Document::SetSettings(const Alphabet& settings) {
  alphabet_.name = settings.name;
  alphabet_.language = settings.language;
  alphabet_.handedness = settings.handedness;
  alphabet_.timing = settings.timing;
  alphabet_.release_table_file = settings.release_table_file;
}

void Document::SetReference(LetterId id, const ReferenceImage* reference) {
  if (reference == nullptr) {
    references_.erase(id);
    return;
  }
  ReferenceImage r = *reference;
  r.Clamp();
  references_[id] = std::move(r);
}

const ReferenceImage* Document::Reference(LetterId id) const {
  const auto it = references_.find(id);
  return it == references_.end() || IndexOf(id) < 0 ? nullptr : &it->second;
}

ReferenceImages Document::References() const {
  ReferenceImages list;
  for (int i = 0; i < letter_count(); ++i) {
    if (const ReferenceImage* r = Reference(ids_[i]))
      list.push_back({alphabet_.letters[i].name, *r});
  }
  return list;
}

bool Document::operator==(const Document& o) const {
  if (ids_ != o.ids_ || References() != o.References() ||
      alphabet_.release_table != o.alphabet_.release_table || alphabet_.name != o.alphabet_.name ||
      alphabet_.language != o.alphabet_.language ||
      alphabet_.handedness != o.alphabet_.handedness || alphabet_.timing != o.alphabet_.timing ||
      alphabet_.release_table_file != o.alphabet_.release_table_file ||
      alphabet_.letters.size() != o.alphabet_.letters.size()) {
    return false;
  }
  for (size_t i = 0; i < alphabet_.letters.size(); ++i) {
    const Letter& a = alphabet_.letters[i];
    const Letter& b = o.alphabet_.letters[i];
    if (a.name != b.name || a.file != b.file || a.gesture != b.gesture || a.loaded != b.loaded) {
      return false;
    }
  }
  return true;
}

}  // namespace dactyl::editor
