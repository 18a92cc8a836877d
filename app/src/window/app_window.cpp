// SPDX-License-Identifier: MIT
#include "dactyl/app/app_window.h"

#include <epoxy/gl.h>
// GLFW after the GL loader.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "dactyl/app/input_queue.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/gl/text_raster.h"
#include "frame_beacon.h"

namespace dactyl::app {
namespace {

// Letters beyond ASCII that spelled text and letter names may hold, and
// the punctuation and arrows the programs print.
const ImWchar* GlyphRanges() {
  static const ImWchar ranges[] = {0x0020, 0x024F, 0x0370, 0x03FF, 0x0400, 0x052F, 0x1E00,
                                   0x1EFF, 0x2000, 0x206F, 0x2190, 0x21FF, 0};
  return ranges;
}

// The queue in front of ImGui's key and character callbacks (which pass
// the events on to the program's own); one window a program.
InputQueue input;
GLFWkeyfun imgui_key = nullptr;
GLFWcharfun imgui_char = nullptr;

void QueueKey(GLFWwindow*, int key, int scancode, int action, int mods) {
  input.Push(InputQueue::Key(key, scancode, action, mods));
}
void QueueChar(GLFWwindow*, unsigned codepoint) { input.Push(InputQueue::Char(codepoint)); }
void QueueButton(GLFWwindow* window, int button, int action, int mods) {
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  input.Push(InputQueue::Button(button, action, mods, x, y));
}

// The mouse as the queue has handed it out: ImGui reads it from here, not
// from the window system's state of the moment.
struct QueuedMouse {
  bool down[3] = {false, false, false};
  bool moved = false;  // A button changed this frame, at (x, y).
  double x = 0, y = 0;
} mouse;

// GLFW's last error while opening the window, for the message that says
// why there is none.
std::string glfw_error;
void KeepGlfwError(int, const char* description) { glfw_error = description; }
std::string Because() { return glfw_error.empty() ? "" : " (" + glfw_error + ")"; }

}  // namespace

GLFWwindow* OpenGlWindow(const char* program, int width, int height, const char* title,
                         int samples) {
  glfwSetErrorCallback(KeepGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "%s: cannot open a window: no display%s\n", program, Because().c_str());
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, samples);
  // The window fits the screen it opens on (1600x900 asked on a 1280x800
  // screen left the editor's right panel off it).
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
    int x = 0, y = 0, w = 0, h = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
    if (w > 0 && h > 0) {
      width = std::min(width, w);
      height = std::min(height, h);
    }
  }
  GLFWwindow* window = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "%s: cannot create an OpenGL 3.3 window%s\n", program, Because().c_str());
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  return window;
}

float InitImGui(GLFWwindow* window, const std::string& data_dir, float font_px, float large_px,
                ImFont** large) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window, &sx, &sy);
  const float scale = std::max(sx, 1.f);
  const std::string font = gl::FindDefaultFont(data_dir);
  if (large != nullptr) *large = nullptr;
  if (!font.empty()) {
    io.Fonts->AddFontFromFileTTF(font.c_str(), font_px * scale, nullptr, GlyphRanges());
    if (large_px > 0 && large != nullptr) {
      *large = io.Fonts->AddFontFromFileTTF(font.c_str(), large_px * scale, nullptr, GlyphRanges());
    }
  }
  ImGui::StyleColorsLight();
  ImGui::GetStyle().ScaleAllSizes(scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  imgui_key = glfwSetKeyCallback(window, QueueKey);
  imgui_char = glfwSetCharCallback(window, QueueChar);
  glfwSetMouseButtonCallback(window, QueueButton);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return scale;
}

void PollEvents(GLFWwindow* window) {
  glfwPollEvents();
  mouse.moved = false;
  for (const InputQueue::Event& e : input.NextFrame()) {
    if (e.is_button) {
      if (e.key >= 0 && e.key < 3) mouse.down[e.key] = e.action != 0;
      mouse.moved = true;
      mouse.x = e.x;
      mouse.y = e.y;
    } else if (e.is_char) {
      imgui_char(window, e.codepoint);
    } else {
      imgui_key(window, e.key, e.scancode, e.action, e.mods);
    }
  }
  ReportFrame(input.waiting());
}

QueuedButtons ReadQueuedButtons() {
  QueuedButtons b;
  for (int i = 0; i < 3; ++i) b.down[i] = mouse.down[i];
  b.changed = mouse.moved;
  b.x = mouse.x;
  b.y = mouse.y;
  return b;
}

void NewImGuiFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  // After the backend, which reads the buttons and the pointer live.
  ImGuiIO& io = ImGui::GetIO();
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = mouse.down[b];
  if (mouse.moved) io.MousePos = ImVec2(float(mouse.x), float(mouse.y));
  ImGui::NewFrame();
}

void CloseGlWindow(GLFWwindow* window) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

bool SaveScreenshot(const std::string& path, int fb_width, int fb_height) {
  if (path.empty()) return true;
  const Problems p = gl::SaveBackBufferPng(fb_width, fb_height, path);
  if (p.HasErrors()) std::fputs(p.ToString().c_str(), stderr);
  return !p.HasErrors();
}

}  // namespace dactyl::app
