// SPDX-License-Identifier: MIT
// For the tests that drive a program through real input (xdotool under
// Xvfb): with DACTYL_FRAME_FILE set, the window's program keeps in that
// file the number of the frame whose input it last took and how many
// window events still wait in the input queue (input_queue.h), as one line
// "FRAME WAITING". A test waits on it for the program to have taken all it
// was sent and drawn the result (tests/e2e/editor_common.sh: settle),
// instead of sleeping for a time that a slow frame outlasts. Without the
// variable, nothing is written.
#ifndef DACTYL_APP_WINDOW_FRAME_BEACON_H_
#define DACTYL_APP_WINDOW_FRAME_BEACON_H_

#include <cstddef>

namespace dactyl::app {

// Called once a frame, after the frame's events were handed out.
void ReportFrame(size_t waiting);

}  // namespace dactyl::app

#endif  // DACTYL_APP_WINDOW_FRAME_BEACON_H_
