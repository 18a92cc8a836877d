// SPDX-License-Identifier: MIT
// Numbers in our files: written in the shortest form that reads back to the
// same float, read strictly (the whole text, finite values only).
#ifndef DACTYL_SRC_IO_NUMBER_FORMAT_H_
#define DACTYL_SRC_IO_NUMBER_FORMAT_H_

#include <string>
#include <string_view>

namespace dactyl::internal {

// Shortest round-trip decimal form; -0 is written as 0.
std::string FormatFloat(float value);

// Parses `text` (surrounding white space allowed) as a finite number. A
// well-formed number too large (or too small) for a float is refused too;
// `out_of_range`, when given, tells that case from text that is no number.
bool ParseFloat(std::string_view text, float* value, bool* out_of_range = nullptr);

// The double nearest to the decimal FormatFloat(value) gives, so that JSON
// writers print the short form.
double FloatToShortDouble(float value);

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_IO_NUMBER_FORMAT_H_
