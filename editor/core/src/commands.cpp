// SPDX-License-Identifier: MIT
#include <utility>
#include <vector>

#include "dactyl/editor/command.h"

namespace dactyl::editor {
namespace {

class SetDofCommand : public Command {
 public:
  SetDofCommand(LetterId letter, int phase, int dof, float before, float after)
      : letter_(letter), phase_(phase), dof_(dof), before_(before), after_(after) {}
  void Do(Document& doc) override { doc.SetPhaseValue(letter_, phase_, dof_, after_); }
  void Undo(Document& doc) override { doc.SetPhaseValue(letter_, phase_, dof_, before_); }
  // The slider's own name: "Undo Index PIP flexion".
  std::string Label() const override { return std::string(GetDofInfo(dof_).label); }
  Touched TouchedBy(bool) const override { return {letter_, phase_}; }
  bool MergeWith(const Command& next) override {
    const auto* other = dynamic_cast<const SetDofCommand*>(&next);
    if (other == nullptr || other->letter_ != letter_ || other->phase_ != phase_ ||
        other->dof_ != dof_) {
      return false;
    }
    after_ = other->after_;
    return true;
  }

 private:
  LetterId letter_;
  int phase_, dof_;
  float before_, after_;
};

// A whole phase set at once; consecutive ones of the same phase (a drag in
// the viewport) merge.
class SetPhaseCommand : public Command {
 public:
  SetPhaseCommand(LetterId letter, int phase, Phase before, Phase after, std::string label)
      : letter_(letter), phase_(phase), before_(before), after_(after), label_(std::move(label)) {}
  void Do(Document& doc) override { Set(doc, after_); }
  void Undo(Document& doc) override { Set(doc, before_); }
  std::string Label() const override { return label_; }
  Touched TouchedBy(bool) const override { return {letter_, phase_}; }
  bool MergeWith(const Command& next) override {
    const auto* other = dynamic_cast<const SetPhaseCommand*>(&next);
    if (other == nullptr || other->letter_ != letter_ || other->phase_ != phase_) return false;
    after_ = other->after_;
    return true;
  }

 private:
  void Set(Document& doc, const Phase& pose) {
    for (int d = 0; d < kDofCount; ++d) doc.SetPhaseValue(letter_, phase_, d, pose[d]);
  }
  LetterId letter_;
  int phase_;
  Phase before_, after_;
  std::string label_;
};

class ReplaceGestureCommand : public Command {
 public:
  ReplaceGestureCommand(LetterId letter, Gesture before, Gesture after, std::string label)
      : letter_(letter),
        before_(std::move(before)),
        after_(std::move(after)),
        label_(std::move(label)) {}
  void Do(Document& doc) override { doc.SetGesture(letter_, after_); }
  void Undo(Document& doc) override { doc.SetGesture(letter_, before_); }
  std::string Label() const override { return label_; }
  // The first phase that differs (its place in the gesture shown).
  Touched TouchedBy(bool undone) const override {
    const Gesture& shown = undone ? before_ : after_;
    const Gesture& other = undone ? after_ : before_;
    const int n = static_cast<int>(shown.phases.size());
    for (int p = 0; p < n; ++p) {
      if (p >= static_cast<int>(other.phases.size()) || shown.phases[p] != other.phases[p]) {
        return {letter_, p};
      }
    }
    return {letter_, n > 0 ? n - 1 : -1};
  }

 private:
  LetterId letter_;
  Gesture before_, after_;
  std::string label_;
};

class AddLetterCommand : public Command {
 public:
  AddLetterCommand(int index, Letter letter) : index_(index), letter_(std::move(letter)) {}
  void Do(Document& doc) override { id_ = doc.InsertLetter(index_, letter_, id_); }
  void Undo(Document& doc) override { doc.RemoveLetter(id_); }
  std::string Label() const override { return "Add letter " + letter_.name; }
  Touched TouchedBy(bool undone) const override { return {undone ? -1 : id_, -1}; }

 private:
  int index_;
  Letter letter_;
  LetterId id_ = -1;
};

class DeleteLetterCommand : public Command {
 public:
  DeleteLetterCommand(LetterId id, int index, Letter letter)
      : id_(id), index_(index), letter_(std::move(letter)) {}
  void Do(Document& doc) override { doc.RemoveLetter(id_); }
  void Undo(Document& doc) override { doc.InsertLetter(index_, letter_, id_); }
  std::string Label() const override { return "Delete letter " + letter_.name; }
  Touched TouchedBy(bool undone) const override { return {undone ? id_ : -1, -1}; }

 private:
  LetterId id_;
  int index_;
  Letter letter_;
};

class RenameLetterCommand : public Command {
 public:
  RenameLetterCommand(LetterId id, std::string old_name, std::string old_file, std::string name,
                      std::string file, ReleaseTable old_table, ReleaseTable table)
      : id_(id),
        old_name_(std::move(old_name)),
        old_file_(std::move(old_file)),
        name_(std::move(name)),
        file_(std::move(file)),
        old_table_(std::move(old_table)),
        table_(std::move(table)) {}
  void Do(Document& doc) override {
    doc.RenameLetter(id_, name_, file_);
    doc.SetReleaseTable(table_);
  }
  void Undo(Document& doc) override {
    doc.RenameLetter(id_, old_name_, old_file_);
    doc.SetReleaseTable(old_table_);
  }
  std::string Label() const override { return "Rename " + old_name_ + " to " + name_; }
  Touched TouchedBy(bool) const override { return {id_, -1}; }

 private:
  LetterId id_;
  std::string old_name_, old_file_, name_, file_;
  ReleaseTable old_table_, table_;
};

class ReplaceSettingsCommand : public Command {
 public:
  ReplaceSettingsCommand(Alphabet before, Alphabet after, std::string label)
      : before_(std::move(before)), after_(std::move(after)), label_(std::move(label)) {}
  void Do(Document& doc) override { doc.SetSettings(after_); }
  void Undo(Document& doc) override { doc.SetSettings(before_); }
  std::string Label() const override { return label_; }

 private:
  Alphabet before_, after_;  // Settings only, no letters.
  std::string label_;
};

class SetReferenceCommand : public Command {
 public:
  SetReferenceCommand(LetterId letter, std::optional<ReferenceImage> before,
                      std::optional<ReferenceImage> after, std::string label)
      : letter_(letter),
        before_(std::move(before)),
        after_(std::move(after)),
        label_(std::move(label)) {}
  void Do(Document& doc) override { doc.SetReference(letter_, after_ ? &*after_ : nullptr); }
  void Undo(Document& doc) override { doc.SetReference(letter_, before_ ? &*before_ : nullptr); }
  std::string Label() const override { return label_; }
  Touched TouchedBy(bool) const override { return {letter_, -1}; }
  bool MergeWith(const Command& next) override {
    const auto* other = dynamic_cast<const SetReferenceCommand*>(&next);
    if (other == nullptr || other->letter_ != letter_ || other->label_ != label_) return false;
    after_ = other->after_;
    return true;
  }

 private:
  LetterId letter_;
  std::optional<ReferenceImage> before_, after_;
  std::string label_;
};

class CompositeCommand : public Command {
 public:
  CompositeCommand(std::vector<std::unique_ptr<Command>> commands, std::string label)
      : commands_(std::move(commands)), label_(std::move(label)) {}
  void Do(Document& doc) override {
    for (auto& c : commands_) c->Do(doc);
  }
  void Undo(Document& doc) override {
    for (auto it = commands_.rbegin(); it != commands_.rend(); ++it) (*it)->Undo(doc);
  }
  std::string Label() const override { return label_; }
  // What the last one done (or, undone, the first one undone last) shows.
  Touched TouchedBy(bool undone) const override {
    if (commands_.empty()) return {};
    return undone ? commands_.front()->TouchedBy(true) : commands_.back()->TouchedBy(false);
  }

 private:
  std::vector<std::unique_ptr<Command>> commands_;
  std::string label_;
};

// `alphabet`'s settings without its letters.
Alphabet SettingsOf(const Alphabet& alphabet) {
  Alphabet settings;
  settings.name = alphabet.name;
  settings.language = alphabet.language;
  settings.handedness = alphabet.handedness;
  settings.timing = alphabet.timing;
  settings.release_table_file = alphabet.release_table_file;
  return settings;
}

class SetReleaseEntryCommand : public Command {
 public:
  SetReleaseEntryCommand(std::string from, std::string to, ReleaseTable::Entry before,
                         ReleaseTable::Entry after)
      : from_(std::move(from)), to_(std::move(to)), before_(before), after_(after) {}
  void Do(Document& doc) override { doc.SetReleaseEntry(from_, to_, after_); }
  void Undo(Document& doc) override { doc.SetReleaseEntry(from_, to_, before_); }
  std::string Label() const override {
    switch (after_.kind) {
      case TransitionKind::kDirect:
        return "Skip release " + from_ + " → " + to_;
      case TransitionKind::kRelease:
        return "Play release " + from_ + " → " + to_;
      case TransitionKind::kPartial:
        break;
    }
    return "Partial release " + from_ + " → " + to_ + " (" + ChainListText(after_.partial.chains) +
           ")";
  }

 private:
  std::string from_, to_;
  ReleaseTable::Entry before_, after_;
};

class ReplaceReleaseTableCommand : public Command {
 public:
  ReplaceReleaseTableCommand(ReleaseTable before, ReleaseTable after, std::string label)
      : before_(std::move(before)), after_(std::move(after)), label_(std::move(label)) {}
  void Do(Document& doc) override { doc.SetReleaseTable(after_); }
  void Undo(Document& doc) override { doc.SetReleaseTable(before_); }
  std::string Label() const override { return label_; }

 private:
  ReleaseTable before_, after_;
  std::string label_;
};

}  // namespace

std::unique_ptr<Command> ReplaceReleaseTable(ReleaseTable before, ReleaseTable after,
                                             std::string label) {
  return std::make_unique<ReplaceReleaseTableCommand>(std::move(before), std::move(after),
                                                      std::move(label));
}

std::unique_ptr<Command> SetDof(LetterId letter, int phase, int dof, float before, float after) {
  return std::make_unique<SetDofCommand>(letter, phase, dof, before, after);
}

std::unique_ptr<Command> SetPhase(LetterId letter, int phase, const Phase& before,
                                  const Phase& after, std::string label) {
  return std::make_unique<SetPhaseCommand>(letter, phase, before, after, std::move(label));
}

std::unique_ptr<Command> ReplaceGesture(LetterId letter, Gesture before, Gesture after,
                                        std::string label) {
  return std::make_unique<ReplaceGestureCommand>(letter, std::move(before), std::move(after),
                                                 std::move(label));
}

std::unique_ptr<Command> AddLetter(int index, Letter letter) {
  return std::make_unique<AddLetterCommand>(index, std::move(letter));
}

std::unique_ptr<Command> DeleteLetter(const Document& doc, LetterId letter) {
  const Letter* l = doc.FindLetter(letter);
  return std::make_unique<DeleteLetterCommand>(letter, doc.IndexOf(letter),
                                               l != nullptr ? *l : Letter{});
}

std::unique_ptr<Command> RenameLetter(const Document& doc, LetterId letter, std::string name,
                                      std::string file) {
  const Letter* l = doc.FindLetter(letter);
  const std::string old_name = l != nullptr ? l->name : "";
  const ReleaseTable& old_table = doc.alphabet().release_table;
  ReleaseTable table;
  const auto renamed = [&](const std::string& n) { return n == old_name ? name : n; };
  for (const auto& [from, to] : old_table.skipped_pairs()) {
    table.SetSkipped(renamed(from), renamed(to), true);
  }
  for (const auto& [pair, partial] : old_table.partial_pairs()) {
    table.SetPartial(renamed(pair.first), renamed(pair.second), partial);
  }
  return std::make_unique<RenameLetterCommand>(letter, old_name, l != nullptr ? l->file : "",
                                               std::move(name), std::move(file), old_table,
                                               std::move(table));
}

bool SameSettings(const Alphabet& a, const Alphabet& b) {
  return a.name == b.name && a.language == b.language && a.handedness == b.handedness &&
         a.timing == b.timing && a.release_table_file == b.release_table_file;
}

std::unique_ptr<Command> ReplaceSettings(const Document& doc, const Alphabet& after,
                                         std::string label) {
  return std::make_unique<ReplaceSettingsCommand>(SettingsOf(doc.alphabet()), SettingsOf(after),
                                                  std::move(label));
}

std::unique_ptr<Command> SetReference(LetterId letter, std::optional<ReferenceImage> before,
                                      std::optional<ReferenceImage> after, std::string label) {
  return std::make_unique<SetReferenceCommand>(letter, std::move(before), std::move(after),
                                               std::move(label));
}

std::unique_ptr<Command> Composite(std::vector<std::unique_ptr<Command>> commands,
                                   std::string label) {
  return std::make_unique<CompositeCommand>(std::move(commands), std::move(label));
}

std::unique_ptr<Command> SetReleaseEntry(std::string from, std::string to,
                                         ReleaseTable::Entry before, ReleaseTable::Entry after) {
  return std::make_unique<SetReleaseEntryCommand>(std::move(from), std::move(to), before, after);
}

std::unique_ptr<Command> SetReleaseSkip(std::string from, std::string to, bool before, bool after) {
  const auto entry = [](bool skip) {
    ReleaseTable::Entry e;
    e.kind = skip ? TransitionKind::kDirect : TransitionKind::kRelease;
    return e;
  };
  return SetReleaseEntry(std::move(from), std::move(to), entry(before), entry(after));
}

}  // namespace dactyl::editor
