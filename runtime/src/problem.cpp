// SPDX-License-Identifier: MIT
#include "dactyl/problem.h"

namespace dactyl {

std::string Problem::ToString() const {
  std::string out = path;
  if (line > 0) out += ":" + std::to_string(line);
  if (!out.empty()) out += ": ";
  out += severity == Severity::kError ? "error: " : "warning: ";
  out += message;
  return out;
}

void Problems::AddError(std::string path, int line, std::string message) {
  items_.push_back({Severity::kError, std::move(path), line, std::move(message)});
}

void Problems::AddWarning(std::string path, int line, std::string message) {
  items_.push_back({Severity::kWarning, std::move(path), line, std::move(message)});
}

void Problems::Append(const Problems& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

void Problems::AppendAtMost(const Problems& other, size_t max) {
  if (other.size() <= max) {
    Append(other);
    return;
  }
  items_.insert(items_.end(), other.items_.begin(), other.items_.begin() + max);
  bool errors = false;
  for (size_t i = max; i < other.size(); ++i) {
    errors = errors || other.items_[i].severity == Severity::kError;
  }
  const size_t rest = other.size() - max;
  Problem summary{errors ? Severity::kError : Severity::kWarning, other.items_[max].path, 0,
                  "... and " + std::to_string(rest) + " more problem" + (rest == 1 ? "" : "s") +
                      " in this file, not shown"};
  items_.push_back(std::move(summary));
}

bool Problems::HasErrors() const { return ErrorCount() > 0; }

int Problems::ErrorCount() const {
  int n = 0;
  for (const Problem& p : items_) n += p.severity == Severity::kError;
  return n;
}

int Problems::WarningCount() const { return static_cast<int>(items_.size()) - ErrorCount(); }

std::string Problems::ToString() const {
  std::string out;
  for (const Problem& p : items_) out += p.ToString() + "\n";
  return out;
}

}  // namespace dactyl
