// SPDX-License-Identifier: MIT
// How big an output may be. dactyl render and export estimate each output
// from the spelled text before they allocate or render anything, and
// refuse one past these caps with a message saying why. Without them a
// 200 KB text asks for 1.7 million GIF frames at 25 fps (hours of
// rendering, gigabytes of file), an export of it at 240 fps for 16 million
// samples (gigabytes of memory), and an alphabet's timing allows a letter
// of 1e10 s.
#ifndef DACTYL_APP_OUTPUT_CAPS_H_
#define DACTYL_APP_OUTPUT_CAPS_H_

#include <cstdint>
#include <string>

namespace dactyl::app {

// The most frames of render --frames or --gif, and the most samples of an
// export's animation: 100,000, 66 minutes of spelling at 25 fps and 27 at
// 60. At the default 480x480 that is under an hour of rendering and about
// 1 GB of GIF; an export's samples take 28 bytes a hand node (about 50 MB),
// far below the 4 GiB a .glb can hold.
inline constexpr int kMaxFrames = 100000;

// The most pixels of a contact sheet: 64 Mpixels, 256 MB in memory (26
// letters in cells of up to 1,500 pixels).
inline constexpr int64_t kMaxSheetPixels = int64_t{64} << 20;

// The frames that show `duration` seconds at `fps` a second, the first at 0
// and the last at or after the end: ceil(duration * fps) + 1, in double so
// that nothing overflows (infinite or NaN when `duration` is).
double FrameCount(double duration, int fps);

// The frames of a video of `duration` seconds at `fps` a second: frame k
// shows the time k / fps for 1 / fps seconds, so ceil(duration * fps) of
// them (at least 1) cover the spelling and the video lasts as long as it,
// within one frame. One fewer than FrameCount: a video player holds the
// last frame, where a looping GIF shows the hand's end pose as its own
// frame.
double VideoFrameCount(double duration, int fps);

// True when FrameCount(duration, fps) is at most kMaxFrames. Otherwise
// prints "dactyl: FLAG: the text takes D s: N frames at F fps; the limit is
// 100000 ..." (`unit` says "frames" or "samples") and returns false.
bool CheckFrameCount(const std::string& flag, double duration, int fps, const char* unit);

// True when a sheet of width x height pixels is at most kMaxSheetPixels.
// Otherwise prints "dactyl: --contact-sheet: WxH pixels for N letters in
// cells of C pixels; the limit is 64 Mpixels ..." and returns false.
bool CheckSheetPixels(int64_t width, int64_t height, int letters, int cell);

}  // namespace dactyl::app

#endif  // DACTYL_APP_OUTPUT_CAPS_H_
