// SPDX-License-Identifier: MIT
#include "dactyl/motion/release_table.h"

namespace dactyl {

std::string_view TransitionKindName(TransitionKind kind) {
  switch (kind) {
    case TransitionKind::kRelease:
      return "release";
    case TransitionKind::kDirect:
      return "direct";
    case TransitionKind::kPartial:
      return "partial";
  }
  return "";
}

bool ReleaseTable::IsSkipped(std::string_view from, std::string_view to) const {
  return skipped_.count(Pair(std::string(from), std::string(to))) > 0;
}

void ReleaseTable::SetSkipped(const std::string& from, const std::string& to, bool skip) {
  const Pair pair(from, to);
  partial_.erase(pair);
  if (skip) {
    skipped_.insert(pair);
  } else {
    skipped_.erase(pair);
  }
}

const PartialRelease* ReleaseTable::Partial(std::string_view from, std::string_view to) const {
  const auto it = partial_.find(Pair(std::string(from), std::string(to)));
  return it == partial_.end() ? nullptr : &it->second;
}

void ReleaseTable::SetPartial(const std::string& from, const std::string& to,
                              const PartialRelease& partial) {
  const Pair pair(from, to);
  skipped_.erase(pair);
  partial_[pair] = partial;
}

TransitionKind ReleaseTable::Kind(std::string_view from, std::string_view to) const {
  if (IsSkipped(from, to)) return TransitionKind::kDirect;
  if (Partial(from, to) != nullptr) return TransitionKind::kPartial;
  return TransitionKind::kRelease;
}

ReleaseTable::Entry ReleaseTable::EntryOf(std::string_view from, std::string_view to) const {
  Entry entry;
  entry.kind = Kind(from, to);
  if (const PartialRelease* p = Partial(from, to)) entry.partial = *p;
  return entry;
}

void ReleaseTable::Set(const std::string& from, const std::string& to, const Entry& entry) {
  if (entry.kind == TransitionKind::kPartial) {
    SetPartial(from, to, entry.partial);
  } else {
    SetSkipped(from, to, entry.kind == TransitionKind::kDirect);
  }
}

}  // namespace dactyl
