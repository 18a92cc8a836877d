// SPDX-License-Identifier: MIT
// Reading and writing gesture files: the paper's XML format, exactly.
//
//   <gesture>
//     <phase><hand_tx>0</hand_tx> ... <pinky_2x>0</pinky_2x></phase>
//     <phase> ... </phase>
//   </gesture>
//
// Two or more <phase> elements, each with the 21 DOF elements in the paper's
// order (dof.h), each holding one number. alphabets/gesture.dtd is the DTD;
// every file written here validates against it.
#ifndef DACTYL_IO_GESTURE_IO_H_
#define DACTYL_IO_GESTURE_IO_H_

#include <string>
#include <string_view>

#include "dactyl/motion/gesture.h"
#include "dactyl/problem.h"

namespace dactyl {

// Parses gesture XML; `path` only names the file in problems. Values outside
// a DOF's limits, missing, repeated, unknown or misplaced elements and text
// that is not a finite number are errors. When the only errors are values
// outside their limits, the gesture is still returned with each of them
// read as its nearest limit ("...; read as 100"), so that one bad number
// never loses a letter: the editor opens it to be repaired, while
// `dactyl check` still reports the error.
Result<Gesture> ParseGesture(std::string_view xml, const std::string& path);
Result<Gesture> LoadGesture(const std::string& path);

// The XML text of a gesture. Numbers use the shortest form that reads back
// to the same float, so load -> save -> load is identical.
std::string FormatGesture(const Gesture& gesture);

// Writes atomically (temporary file, flush, rename); an unchanged file is not
// rewritten. `written`, when set, tells whether the file was written.
Problems SaveGesture(const std::string& path, const Gesture& gesture, bool* written = nullptr);

}  // namespace dactyl

#endif  // DACTYL_IO_GESTURE_IO_H_
