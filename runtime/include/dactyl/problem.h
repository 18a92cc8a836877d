// SPDX-License-Identifier: MIT
// Problems found while reading or checking files, and Result<T>.
//
// Every loader in dactyl_core reports bad data as Problems instead of
// throwing: each Problem names the file, the line (0 when the problem is not
// tied to a line) and what is wrong, and prints the way compilers do:
//   alphabets/international/B.xml:14: error: phase 2: missing <wrist_x>
// Loaders collect every problem they find so that a caller can show all of
// them at once.
#ifndef DACTYL_PROBLEM_H_
#define DACTYL_PROBLEM_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dactyl {

enum class Severity { kError, kWarning };

// One thing wrong with one file.
struct Problem {
  Severity severity = Severity::kError;
  std::string path;  // File the problem is in; may be empty.
  int line = 0;      // 1-based line number, or 0 when it has none.
  std::string message;

  // "path:line: error: message" (the line part is left out when 0).
  std::string ToString() const;
};

// An ordered list of problems.
class Problems {
 public:
  void AddError(std::string path, int line, std::string message);
  void AddWarning(std::string path, int line, std::string message);
  void Add(Problem problem) { items_.push_back(std::move(problem)); }
  void Append(const Problems& other);
  // Appends the first `max` of `other`, and then, when more are left, one
  // problem saying how many were not shown (an error when any of them is).
  void AppendAtMost(const Problems& other, size_t max);

  bool HasErrors() const;
  int ErrorCount() const;
  int WarningCount() const;
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }
  const Problem& operator[](size_t i) const { return items_[i]; }
  std::vector<Problem>::const_iterator begin() const { return items_.begin(); }
  std::vector<Problem>::const_iterator end() const { return items_.end(); }

  // Every problem on its own line.
  std::string ToString() const;

 private:
  std::vector<Problem> items_;
};

// A value that may be missing, with the problems met while making it. A value
// can be present together with errors: an alphabet with one broken letter
// still loads its other letters.
template <typename T>
struct Result {
  std::optional<T> value;
  Problems problems;

  // True when there is a value and no error.
  bool ok() const { return value.has_value() && !problems.HasErrors(); }
};

}  // namespace dactyl

#endif  // DACTYL_PROBLEM_H_
