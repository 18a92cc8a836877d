// SPDX-License-Identifier: MIT
#include "dactyl/motion/speller.h"

#include <algorithm>
#include <unordered_map>

#include "motion/text_segments.h"

namespace dactyl {
namespace {

using internal::Grapheme;
using internal::GraphemeKind;

struct Token {
  enum class Kind { kLetter, kWordBreak, kClause, kSentence, kSkipped };
  Kind kind = Kind::kSkipped;
  int letter_id = -1;
  size_t offset = 0;
  size_t length = 0;
  SkippedText::Reason reason = SkippedText::Reason::kNotInAlphabet;
};

// Matches grapheme runs to letters, longest first.
class LetterMatcher {
 public:
  explicit LetterMatcher(const Alphabet& alphabet) {
    for (int i = 0; i < static_cast<int>(alphabet.letters.size()); ++i) {
      const Letter& letter = alphabet.letters[i];
      const std::vector<Grapheme> parts = internal::SegmentText(letter.name);
      if (parts.empty()) continue;
      std::string key;
      for (const Grapheme& g : parts) key += g.folded;
      // The first letter of a name wins; the manifest loader rejects
      // duplicates.
      ids_.emplace(key, i);
      max_graphemes_ = std::max(max_graphemes_, static_cast<int>(parts.size()));
    }
  }

  // The letter starting at graphemes[begin] and how many graphemes it takes.
  std::pair<int, int> Match(const std::vector<Grapheme>& graphemes, int begin) const {
    const int available = static_cast<int>(graphemes.size()) - begin;
    for (int n = std::min(max_graphemes_, available); n >= 1; --n) {
      std::string key;
      bool letters_only = true;
      for (int k = begin; k < begin + n; ++k) {
        letters_only &= graphemes[k].kind == GraphemeKind::kOther;
        key += graphemes[k].folded;
      }
      if (!letters_only) continue;
      const auto it = ids_.find(key);
      if (it != ids_.end()) return {it->second, n};
    }
    return {-1, 1};
  }

 private:
  std::unordered_map<std::string, int> ids_;
  int max_graphemes_ = 0;
};

std::vector<Token> Tokenize(std::string_view text, const Alphabet& alphabet) {
  const std::vector<Grapheme> graphemes = internal::SegmentText(text);
  const LetterMatcher matcher(alphabet);
  std::vector<Token> tokens;
  int i = 0;
  while (i < static_cast<int>(graphemes.size())) {
    const Grapheme& g = graphemes[i];
    Token token;
    token.offset = g.offset;
    token.length = g.length;
    int used = 1;
    switch (g.kind) {
      case GraphemeKind::kSpace:
        token.kind = Token::Kind::kWordBreak;
        break;
      case GraphemeKind::kClauseStop:
        token.kind = Token::Kind::kClause;
        break;
      case GraphemeKind::kSentenceStop:
        token.kind = Token::Kind::kSentence;
        break;
      case GraphemeKind::kInvalid:
        token.kind = Token::Kind::kSkipped;
        token.reason = SkippedText::Reason::kInvalidUtf8;
        break;
      case GraphemeKind::kOther: {
        const auto [id, n] = matcher.Match(graphemes, i);
        used = n;
        if (id >= 0 && alphabet.letters[id].loaded) {
          token.kind = Token::Kind::kLetter;
          token.letter_id = id;
        } else {
          token.kind = Token::Kind::kSkipped;
          token.reason =
              id >= 0 ? SkippedText::Reason::kLetterNotLoaded : SkippedText::Reason::kNotInAlphabet;
        }
        const Grapheme& last = graphemes[i + used - 1];
        token.length = last.offset + last.length - g.offset;
        break;
      }
    }
    tokens.push_back(token);
    i += used;
  }
  return tokens;
}

// Appends keys to a timeline, keeping the time and pose of the last one.
class TimelineBuilder {
 public:
  TimelineBuilder(const TimingSettings& timing, float speed)
      : pace_(SecondsPerUnit(timing)), min_transition_(timing.min_transition), speed_(speed) {}

  Timeline& timeline() { return timeline_; }
  float time() const { return time_; }

  void Start(const Phase& pose, int letter, int phase) {
    time_ = 0;
    Add(pose, letter, phase, true);
  }
  void MoveTo(const Phase& pose, int letter, int phase, bool stop) {
    MoveFor(TransitionDuration(timeline_.keys.back().pose, pose, pace_, min_transition_), pose,
            letter, phase, stop);
  }
  // The same in `seconds` at speed 1.
  void MoveFor(float seconds, const Phase& pose, int letter, int phase, bool stop) {
    time_ += seconds / speed_;
    Add(pose, letter, phase, stop);
  }
  const DofPace& pace() const { return pace_; }
  // Stays at the last key's pose for `seconds` at speed 1.
  void Wait(float seconds) {
    if (seconds <= 0) return;
    TimelineKey& last = timeline_.keys.back();
    last.stop = true;
    time_ += seconds / speed_;
    const TimelineKey copy = last;
    Add(copy.pose, copy.letter, copy.phase, true);
  }

 private:
  void Add(const Phase& pose, int letter, int phase, bool stop) {
    TimelineKey key;
    key.time = time_;
    key.pose = pose;
    key.letter = letter;
    key.phase = phase;
    key.stop = stop;
    timeline_.keys.push_back(key);
  }

  const DofPace pace_;
  const float min_transition_;
  const float speed_;
  Timeline timeline_;
  float time_ = 0;
};

// The phase moved sideways by `offset_cm`, kept inside hand_tx's limits.
Phase Slid(Phase phase, float offset_cm) {
  const DofInfo& tx = GetDofInfo(Dof::kHandTx);
  phase[Dof::kHandTx] = std::clamp(phase[Dof::kHandTx] + offset_cm, tx.min, tx.max);
  return phase;
}

}  // namespace

std::string FoldForMatching(std::string_view utf8) { return internal::Fold(utf8); }

namespace {

// Builds the timeline of tokens (letters, separators, skipped text).
SpellResult SpellTokens(const std::vector<Token>& tokens, const Alphabet& alphabet,
                        const SpellOptions& options) {
  SpellResult result;
  const TimingSettings& timing = alphabet.timing;
  const float speed = std::clamp(options.speed, kMinSpeed, kMaxSpeed);

  const int n = static_cast<int>(alphabet.letters.size());
  using Releases = SpellOptions::Releases;
  // Each pair's way, by letter index: the table's, or the option's.
  std::vector<TransitionKind> kinds(static_cast<size_t>(n) * n,
                                    options.releases == Releases::kAlwaysSkip
                                        ? TransitionKind::kDirect
                                        : TransitionKind::kRelease);
  std::vector<const PartialRelease*> partials(static_cast<size_t>(n) * n, nullptr);
  if (options.releases == Releases::kTable) {
    for (const auto& [from, to] : alphabet.release_table.skipped_pairs()) {
      const int a = alphabet.FindLetter(from);
      const int b = alphabet.FindLetter(to);
      if (a >= 0 && b >= 0) kinds[static_cast<size_t>(a) * n + b] = TransitionKind::kDirect;
    }
    for (const auto& [pair, partial] : alphabet.release_table.partial_pairs()) {
      const int a = alphabet.FindLetter(pair.first);
      const int b = alphabet.FindLetter(pair.second);
      if (a < 0 || b < 0) continue;
      kinds[static_cast<size_t>(a) * n + b] = TransitionKind::kPartial;
      partials[static_cast<size_t>(a) * n + b] = &partial;
    }
  }

  const float slide_direction = alphabet.handedness == Handedness::kRight ? -1.f : 1.f;
  TimelineBuilder builder(timing, speed);
  Timeline& timeline = builder.timeline();
  size_t letter_tokens = 0, max_phases = 0;
  for (const Token& token : tokens) letter_tokens += token.kind == Token::Kind::kLetter;
  for (const Letter& letter : alphabet.letters) {
    max_phases = std::max(max_phases, letter.gesture.phases.size());
  }
  timeline.letters.reserve(letter_tokens);
  timeline.keys.reserve(letter_tokens * (max_phases + 2));
  std::vector<float> slide;  // hand_tx offset of each spelled letter, cm.
  bool separated = false;    // A separator came after the previous letter.
  float pause = 0;           // The longest pause among those separators.

  // After a partial release, how long the way from the via pose to the
  // next letter takes (seconds at speed 1), or -1: the paper's rule.
  float next_leg = -1;
  // Holds the previous letter, then plays its release, a partial release
  // or neither toward `next_id` (-1 at the end of the text), whose first
  // pose is `next`.
  auto finish_previous = [&](int next_id, const Phase& next) {
    next_leg = -1;
    const int index = static_cast<int>(timeline.letters.size()) - 1;
    TimelineLetter& prev = timeline.letters[index];
    const Gesture& g = alphabet.letters[prev.letter_id].gesture;
    prev.word_end = separated || next_id < 0;
    builder.Wait(timing.hold * (prev.word_end ? timing.word_end_hold_factor : 1.f));
    prev.hold_end = builder.time();
    const size_t pair = static_cast<size_t>(prev.letter_id) * n + std::max(next_id, 0);
    const TransitionKind kind = next_id < 0 ? TransitionKind::kRelease : kinds[pair];
    prev.release_played = kind == TransitionKind::kRelease;
    const Phase release = Slid(g.Release(), slide[index]);
    if (prev.release_played) {
      builder.MoveTo(release, index, g.ReleaseIndex(), next_id < 0);
    } else if (kind == TransitionKind::kPartial) {
      // The hand eases into the via pose and out of it (a stop of no
      // length): each leg a straight path, as the sweep proved it. A pause
      // is made at the hold, not on the way.
      builder.Wait(pause);
      pause = 0;
      prev.partial = true;
      prev.partial_chains = partials[pair]->chains;
      const Phase hold = timeline.keys.back().pose;
      const Phase via = ViaPose(hold, release, next, *partials[pair]);
      const ViaLegs legs = ViaLegDurations(hold, via, next, builder.pace(), timing.min_transition);
      builder.MoveFor(legs.first, via, index, g.ReleaseIndex(), true);
      next_leg = legs.second;
    }
    builder.Wait(pause);
    prev.end = builder.time();
  };

  for (const Token& token : tokens) {
    switch (token.kind) {
      case Token::Kind::kWordBreak:
        separated = true;
        pause = std::max(pause, timing.word_pause);
        continue;
      case Token::Kind::kClause:
        separated = true;
        pause = std::max(pause, timing.clause_pause);
        continue;
      case Token::Kind::kSentence:
        separated = true;
        pause = std::max(pause, timing.sentence_pause);
        continue;
      case Token::Kind::kSkipped:
        result.skipped.push_back({token.offset, token.length, token.reason});
        continue;
      case Token::Kind::kLetter:
        break;
    }
    const bool first = timeline.letters.empty();
    TimelineLetter letter;
    letter.letter_id = token.letter_id;
    letter.text_offset = token.offset;
    letter.text_length = token.length;
    letter.doubled = !first && !separated && timeline.letters.back().letter_id == token.letter_id;
    float offset = 0;
    if (letter.doubled) {
      offset = slide.back() == 0 ? slide_direction * timing.double_letter_slide : 0.f;
    }
    const Gesture& g = alphabet.letters[token.letter_id].gesture;
    if (!first) finish_previous(token.letter_id, Slid(g.phases.front(), offset));
    separated = false;
    pause = 0;

    const int index = static_cast<int>(timeline.letters.size());
    letter.start = builder.time();
    letter.first_key = static_cast<int>(timeline.keys.size());
    for (int p = 0; p <= g.HoldIndex(); ++p) {
      const Phase pose = Slid(g.phases[p], offset);
      if (first && p == 0) {
        builder.Start(pose, index, p);
      } else if (p == 0 && next_leg >= 0) {
        builder.MoveFor(next_leg, pose, index, p, p == g.HoldIndex());
      } else {
        builder.MoveTo(pose, index, p, p == g.HoldIndex());
      }
    }
    letter.hold_start = builder.time();
    timeline.letters.push_back(letter);
    slide.push_back(offset);
  }
  if (!timeline.letters.empty()) {
    pause = 0;
    finish_previous(-1, Phase{});
  }
  result.timeline = std::move(timeline);
  return result;
}

}  // namespace

SpellResult Spell(std::string_view text, const Alphabet& alphabet, const SpellOptions& options) {
  return SpellTokens(Tokenize(text, alphabet), alphabet, options);
}

SpellResult SpellLetters(const std::vector<int>& ids, const Alphabet& alphabet,
                         const SpellOptions& options) {
  std::vector<Token> tokens;
  for (size_t i = 0; i < ids.size(); ++i) {
    Token token;
    token.offset = i;
    token.length = 1;
    const int id = ids[i];
    const bool valid = id >= 0 && id < static_cast<int>(alphabet.letters.size());
    if (valid && alphabet.letters[id].loaded) {
      token.kind = Token::Kind::kLetter;
      token.letter_id = id;
    } else {
      token.reason =
          valid ? SkippedText::Reason::kLetterNotLoaded : SkippedText::Reason::kNotInAlphabet;
    }
    tokens.push_back(token);
  }
  return SpellTokens(tokens, alphabet, options);
}

}  // namespace dactyl
