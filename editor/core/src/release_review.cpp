// SPDX-License-Identifier: MIT
#include "dactyl/editor/release_review.h"

#include <cstdio>

#include "dactyl/app/release_stats.h"
#include "dactyl/io/file_util.h"

namespace dactyl::editor {
namespace {

// "skips the release", "plays the release", "moves thumb index aside
// (via 0.5 at 0.5, late)".
std::string KindText(TransitionKind kind, const PartialRelease& p) {
  switch (kind) {
    case TransitionKind::kDirect:
      return "skips the release";
    case TransitionKind::kRelease:
      return "plays the release";
    case TransitionKind::kPartial:
      break;
  }
  char detail[64];
  std::snprintf(detail, sizeof detail, " aside (via %.2g at %.2g%s%s)", p.via, p.at,
                p.stagger == Stagger::kNone ? "" : ", ",
                p.stagger == Stagger::kNone ? "" : std::string(StaggerName(p.stagger)).c_str());
  return "moves " + ChainListText(p.chains) + detail;
}

}  // namespace

ReleaseReview::ReleaseReview(const HandModel& model) : model_(&model), collisions_(model) {}

bool ReleaseReview::Update(const Alphabet& alphabet, const ProgressHook& progress) {
  bool stopped = false;
  const std::vector<ReleaseSuggestion> suggestions = SuggestReleases(
      alphabet, *model_, kDefaultCollisionTolerance, [&](int64_t done, int64_t total) {
        stopped = !ReportProgress(progress, done, total);
        return !stopped;
      });
  if (stopped) return false;
  size_ = static_cast<int>(alphabet.letters.size());
  names_.clear();
  for (const Letter& letter : alphabet.letters) names_.push_back(letter.name);
  suggestions_ = suggestions;
  cells_.assign(static_cast<size_t>(size_) * size_, -1);
  for (size_t k = 0; k < suggestions_.size(); ++k) {
    const ReleaseSuggestion& s = suggestions_[k];
    cells_[static_cast<size_t>(s.from) * size_ + s.to] = static_cast<int>(k);
  }
  return true;
}

bool ReleaseReview::MadeFor(const Alphabet& alphabet) const {
  if (alphabet.letters.size() != names_.size()) return false;
  for (size_t i = 0; i < names_.size(); ++i) {
    if (alphabet.letters[i].name != names_[i]) return false;
  }
  return true;
}

const ReleaseSuggestion* ReleaseReview::At(int from, int to) const {
  if (from < 0 || to < 0 || from >= size_ || to >= size_) return nullptr;
  const size_t i = static_cast<size_t>(from) * size_ + to;
  return cells_[i] >= 0 ? &suggestions_[cells_[i]] : nullptr;
}

ReleaseReview::Counts ReleaseReview::Count(const Alphabet& alphabet) const {
  return app::CountReleaseStats(alphabet, suggestions_);
}

bool ReleaseReview::Shows(const Alphabet& alphabet, int from, int to, ReleaseFilter filter) const {
  const ReleaseSuggestion* s = At(from, to);
  if (s == nullptr) return false;
  switch (filter) {
    case ReleaseFilter::kAll:
      return true;
    case ReleaseFilter::kCollides:
      return s->direct_collides;
    case ReleaseFilter::kDisagrees:
      return alphabet.release_table.Kind(alphabet.letters[from].name, alphabet.letters[to].name) !=
             s->kind();
  }
  return true;
}

ReleaseTable ReleaseReview::SuggestedTable(const Alphabet& alphabet) const {
  ReleaseTable table;
  for (int a = 0; a < size_; ++a) {
    for (int b = 0; b < size_; ++b) {
      const ReleaseSuggestion* s = At(a, b);
      if (s != nullptr) {
        table.Set(alphabet.letters[a].name, alphabet.letters[b].name, {s->kind(), s->partial});
      }
    }
  }
  return table;
}

PartialRelease ReleaseReview::PartialFor(const Alphabet& alphabet, int from, int to) const {
  const int n = static_cast<int>(alphabet.letters.size());
  if (from >= 0 && to >= 0 && from < n && to < n) {
    const PartialRelease* p =
        alphabet.release_table.Partial(alphabet.letters[from].name, alphabet.letters[to].name);
    if (p != nullptr) return *p;
  }
  const ReleaseSuggestion* s = At(from, to);
  if (s != nullptr && s->partial_found) return s->partial;
  return kEveryChainToTheRelease;
}

Problems ReleaseReview::StuckTransitions(const Alphabet& alphabet, const std::string& dir) const {
  Problems problems;
  for (int a = 0; a < size_; ++a) {
    for (int b = 0; b < size_; ++b) {
      const ReleaseSuggestion* s = At(a, b);
      if (s == nullptr || !s->release_collides || s->partial_found) continue;
      problems.AddWarning(JoinPath(dir, alphabet.letters[a].file), 0,
                          DescribeReleaseCollision(alphabet, collisions_, *s));
    }
  }
  return problems;
}

std::string ReleaseReview::Describe(const Alphabet& alphabet, int from, int to) const {
  const ReleaseSuggestion* s = At(from, to);
  if (s == nullptr) return "";
  const std::string& a = alphabet.letters[from].name;
  const std::string& b = alphabet.letters[to].name;
  const ReleaseTable::Entry entry = alphabet.release_table.EntryOf(a, b);
  std::string text = a + " -> " + b + ": the table " + KindText(entry.kind, entry.partial) + "\n";
  text += "Suggestion: " + KindText(s->kind(), s->partial) +
          (entry != ReleaseTable::Entry{s->kind(), s->partial} ? "  (disagrees)" : "") + "\n";
  text += "Direct (release skipped): ";
  text += s->direct_collides ? DescribePathContact(collisions_, s->direct_worst, false) : "free";
  text += "\nThrough the release: ";
  text += s->release_collides ? DescribePathContact(collisions_, s->release_worst, true) : "free";
  char times[160];
  std::snprintf(times, sizeof times, "\nTimes: direct %.0f ms, release %.0f ms",
                1000 * s->direct_seconds, 1000 * s->release_seconds);
  text += times;
  if (s->partial_found) {
    std::snprintf(times, sizeof times, ", partial %.0f ms", 1000 * s->partial_seconds);
    text += times;
  }
  return text;
}

}  // namespace dactyl::editor
