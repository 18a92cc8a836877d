// SPDX-License-Identifier: MIT
// The release table: for each ordered pair of letters (from, to), how the
// hand goes from from's hold to `to`: through from's whole release phase,
// straight (the release skipped), or through a partial release (only some
// chains move aside; partial_release.h).
//
// A pair that is not listed plays the release: the safe default, since the
// release is what keeps fingers from passing through each other.
#ifndef DACTYL_MOTION_RELEASE_TABLE_H_
#define DACTYL_MOTION_RELEASE_TABLE_H_

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "dactyl/motion/partial_release.h"

namespace dactyl {

enum class TransitionKind { kRelease, kDirect, kPartial };
std::string_view TransitionKindName(TransitionKind kind);  // "release", "direct", "partial"

class ReleaseTable {
 public:
  using Pair = std::pair<std::string, std::string>;
  // One pair's entry, whatever its kind.
  struct Entry {
    TransitionKind kind = TransitionKind::kRelease;
    PartialRelease partial;  // For kPartial.
    bool operator==(const Entry& o) const {
      return kind == o.kind && (kind != TransitionKind::kPartial || partial == o.partial);
    }
    bool operator!=(const Entry& o) const { return !(*this == o); }
  };
  Entry EntryOf(std::string_view from, std::string_view to) const;
  void Set(const std::string& from, const std::string& to, const Entry& entry);

  // True when the release of `from` is skipped before `to`.
  bool IsSkipped(std::string_view from, std::string_view to) const;
  // Marks the pair as skipped (true) or as playing the release (false);
  // either way it is no longer partial.
  void SetSkipped(const std::string& from, const std::string& to, bool skip);
  // The pair's partial release, or null.
  const PartialRelease* Partial(std::string_view from, std::string_view to) const;
  // Makes the pair partial (no longer skipped).
  void SetPartial(const std::string& from, const std::string& to, const PartialRelease& partial);
  TransitionKind Kind(std::string_view from, std::string_view to) const;
  // Every skipped pair, sorted.
  const std::set<Pair>& skipped_pairs() const { return skipped_; }
  // Every partial pair, sorted.
  const std::map<Pair, PartialRelease>& partial_pairs() const { return partial_; }
  int SkipCount() const { return static_cast<int>(skipped_.size()); }

  bool operator==(const ReleaseTable& o) const {
    return skipped_ == o.skipped_ && partial_ == o.partial_;
  }
  bool operator!=(const ReleaseTable& o) const { return !(*this == o); }

 private:
  std::set<Pair> skipped_;
  std::map<Pair, PartialRelease> partial_;
};

}  // namespace dactyl

#endif  // DACTYL_MOTION_RELEASE_TABLE_H_
