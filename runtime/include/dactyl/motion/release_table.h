// SPDX-License-Identifier: MIT
// The release table: for each ordered pair of letters (from, to), whether
// from's release phase is skipped when `to` follows it.
//
// A pair that is not listed plays the release: the safe default, since the
// release is what keeps fingers from passing through each other.
#ifndef DACTYL_MOTION_RELEASE_TABLE_H_
#define DACTYL_MOTION_RELEASE_TABLE_H_

#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace dactyl {

class ReleaseTable {
 public:
  using Pair = std::pair<std::string, std::string>;

  // True when the release of `from` is skipped before `to`.
  bool IsSkipped(std::string_view from, std::string_view to) const;
  // Marks the pair as skipped (true) or as playing the release (false).
  void SetSkipped(const std::string& from, const std::string& to, bool skip);
  // Every skipped pair, sorted.
  const std::set<Pair>& skipped_pairs() const { return skipped_; }
  int SkipCount() const { return static_cast<int>(skipped_.size()); }

  bool operator==(const ReleaseTable& o) const { return skipped_ == o.skipped_; }
  bool operator!=(const ReleaseTable& o) const { return !(*this == o); }

 private:
  std::set<Pair> skipped_;
};

}  // namespace dactyl

#endif  // DACTYL_MOTION_RELEASE_TABLE_H_
