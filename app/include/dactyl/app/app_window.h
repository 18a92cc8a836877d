// SPDX-License-Identifier: MIT
// The window both desktop programs (dactyl-play, dactyl-editor) open: GLFW
// with an OpenGL 3.3 core context, Dear ImGui with a Unicode font, and the
// scripted-run screenshot.
// Keys, characters and mouse buttons reach ImGui in order, however short
// or slow the frame (input_queue.h).
#ifndef DACTYL_APP_APP_WINDOW_H_
#define DACTYL_APP_APP_WINDOW_H_

#include <string>

struct GLFWwindow;
struct ImFont;

namespace dactyl::app {

// Initializes GLFW and opens a width x height window (at most the primary
// screen's work area) with a GL 3.3 core context made current, with
// `samples` samples a pixel (0: no multisampling); null, after a message
// naming `program`, when there is no display or no such context.
GLFWwindow* OpenGlWindow(const char* program, int width, int height, const char* title,
                         int samples);

// Sets up ImGui on `window` with DejaVu Sans (Latin, Latin Extended, Greek,
// Cyrillic) at `font_px` scaled by the monitor's content scale, plus a
// second size `large_px` (0 for none) returned in `large`. Returns the
// scale.
float InitImGui(GLFWwindow* window, const std::string& data_dir, float font_px, float large_px = 0,
                ImFont** large = nullptr);

// Polls the window system's events and hands this frame's keys and
// characters to ImGui and the program's callbacks (input_queue.h; the
// queue is installed by InitImGui).
void PollEvents(GLFWwindow* window);
// Starts ImGui's frame (both backends, then ImGui) with the mouse buttons
// as the queue handed them out this frame, and the pointer where it was
// when a button changed.
void NewImGuiFrame();
// The mouse buttons as the queue handed them out this frame (left, right,
// middle), and, when one changed this frame, where the pointer was then:
// what the programs' own mouse handling reads (app::ReadMouse), so that a
// click during a slow frame lands where it was made.
struct QueuedButtons {
  bool down[3] = {false, false, false};
  bool changed = false;
  double x = 0, y = 0;
};
QueuedButtons ReadQueuedButtons();

// Shuts ImGui down, destroys the window and ends GLFW.
void CloseGlWindow(GLFWwindow* window);

// At the end of a `--frames N` run: writes the back buffer to `path` when
// it is not empty. False (after printing why) when the PNG cannot be
// written.
bool SaveScreenshot(const std::string& path, int fb_width, int fb_height);

}  // namespace dactyl::app

#endif  // DACTYL_APP_APP_WINDOW_H_
