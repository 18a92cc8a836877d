// SPDX-License-Identifier: MIT
// dactyl-editor [DIR]: GLFW + Dear ImGui setup and the main loop only; the
// window's contents are EditorApp's.
#include <epoxy/gl.h>
// GLFW after the GL loader.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/app/app_window.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/main_guard.h"
#include "dactyl/app/options.h"
#include "dactyl/editor/user_paths.h"
#include "dactyl/gl/image.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/gl/text_raster.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/io/file_util.h"
#include "dactyl/io/platform.h"
#include "editor_app.h"

namespace {

using namespace dactyl;

constexpr const char* kHelp = R"(Usage: dactyl-editor [DIR] [OPTIONS]

Opens the alphabet in DIR (a folder holding alphabet.json, or the name of a
bundled alphabet; default: international) for editing.

Options:
  --size WxH          window size (default 1600x900)
  --samples N         multisampling: 0 (off), 2, 4, 8 (default) or 16 samples a
                      pixel; 0 draws faster on a machine without a GPU
  --frames N          run N frames, then exit (for tests)
  --screenshot FILE   with --frames: save the last frame as a PNG
  --data DIR          folder holding alphabets/ and assets/
  --letter L          select letter L (its hold phase) at start
  --view NAME         viewer (default), signer, side or top
  --ghosts            show the previous and next phase see-through
  --skeleton          draw bones and joint axes
  --left              show a left hand (mirrored; Ctrl+L switches)
  --mesh KIND         skin (default: the skinned hand) or segments (View menu)
  --hand FILE.glb     a rigged glTF hand instead of the bundled skin
  --hand-map FILE     how its joints sit on the model (docs/file-formats.md)
  --tab NAME          open a tab at start: release (the release table),
                      word (the word preview), phase, timeline or
                      lookalikes
  --release-cell A,B  select the release-table cell A -> B (with --tab release)
  --word TEXT         text for the word preview
  --export FILE       export the word preview at start: FILE.gif, .mp4 or
                      .webm (the viewport's view, 360 px at 25 fps, with its
                      progress shown), .glb or .gltf;
                      with --frames N the run ends once it is written
  --print-phase       print the selected phase's values as the editor shows
                      them (for tests)

The window keeps its size from one session to the next.

Keys: Ctrl+S save, Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, Ctrl+L left or right
hand, Ctrl+Q quit; drag in the
viewport to turn the hand, right- or middle-drag to pan, wheel to zoom.
)";

// The window size of the last session.
std::string WindowFile() { return editor::UserConfigDir() + "/editor-window.txt"; }

bool LoadWindowSize(int* width, int* height) {
  std::FILE* f = OpenFile(WindowFile(), "r");
  if (f == nullptr) return false;
  int w = 0, h = 0;
  const bool ok =
      std::fscanf(f, "%d %d", &w, &h) == 2 && w >= 640 && h >= 480 && w <= 8192 && h <= 8192;
  std::fclose(f);
  if (ok) {
    *width = w;
    *height = h;
  }
  return ok;
}

void SaveWindowSize(int width, int height) {
  if (!editor::MakeDirs(editor::UserConfigDir())) return;
  WriteFileAtomic(WindowFile(), std::to_string(width) + " " + std::to_string(height) + "\n");
}

// CPU time of the calling thread, seconds.
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

// Wall-clock time, seconds.
double WallSeconds() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct Window {
  editor::EditorApp* app = nullptr;
  float wheel = 0;  // Scrolled since the last frame.
};

// The pointer, its buttons and the wheel, for the viewport's camera.
void OnKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* win = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (win->app->Shortcut(key, mods)) glfwSetWindowShouldClose(w, GLFW_TRUE);  // Asks first.
}

// Back in the window: files another program changed meanwhile are noticed.
void OnFocus(GLFWwindow* w, int focused) {
  if (focused) static_cast<Window*>(glfwGetWindowUserPointer(w))->app->CheckDisk();
}

// A dropped alphabet folder (or a gesture file inside one) is opened.
void OnDrop(GLFWwindow* w, int count, const char** paths) {
  if (count < 1) return;
  std::string path = paths[0];
  const PathInfo info = StatPath(path);
  if (info.exists && !info.is_folder) {
    path = path.substr(0, path.find_last_of(kPathSeparators));
  }
  static_cast<Window*>(glfwGetWindowUserPointer(w))->app->RequestOpen(path);
}

void OnScroll(GLFWwindow* w, double, double dy) {
  static_cast<Window*>(glfwGetWindowUserPointer(w))->wheel += float(dy);
}

int Run(int argc, char** argv) {
  using namespace dactyl::app;
  Args args;
  if (!ParseArgs(
          argc, argv, 1,
          {"--data", "--size", "--frames", "--screenshot", "--letter", "--view", "--tab",
           "--release-cell", "--word", "--export", "--mesh", "--hand", "--hand-map", "--samples"},
          {"--ghosts", "--skeleton", "--left", "--print-phase"}, &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  int width = 1600, height = 900;
  LoadWindowSize(&width, &height);
  int frames_limit = -1;
  std::optional<gl::View> view;
  HandMeshChoice hand_mesh;
  int samples = kDefaultSamples;
  constexpr const char* kProgram = "dactyl-editor";
  if (!SizeOption(args, 640, 480, &width, &height, kProgram) ||
      !FramesOption(args, &frames_limit, kProgram) || !ViewOption(args, &view, kProgram) ||
      !HandMeshOptions(args, &hand_mesh, kProgram) || !SamplesOption(args, &samples, kProgram)) {
    return kExitUsage;
  }
  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir =
      ResolveAlphabetDir(args.positional.empty() ? "international" : args.positional[0], data);

  GLFWwindow* window = app::OpenGlWindow("dactyl-editor", width, height, "Dactyl editor", samples);
  if (window == nullptr) return kExitProblems;
  glfwSwapInterval(frames_limit > 0 ? 0 : 1);

  int exit_code = kExitOk;
  {
    editor::EditorApp app;
    if (!app.Init(data, hand_mesh)) return kExitProblems;
    const double open_start = WallSeconds();
    app.Open(dir);
    if (args.Has("--letter")) {
      const int i = app.doc().alphabet().FindLetter(args.Get("--letter"));
      if (i < 0) {
        std::fprintf(stderr, "dactyl-editor: no letter '%s' in %s\n", args.Get("--letter").c_str(),
                     dir.c_str());
        return kExitUsage;
      }
      app.state().letter = app.doc().IdAt(i);
      app.state().phase = std::max(0, app.doc().alphabet().letters[i].gesture.HoldIndex());
    }
    if (view) app.camera().SetView(*view);
    if (args.Has("--print-phase")) {
      const Letter* letter = app.doc().FindLetter(app.state().letter);
      if (letter != nullptr && letter->loaded) {
        const Phase& p = letter->gesture.phases[app.state().phase];
        std::printf("%s phase %d:", letter->name.c_str(), app.state().phase + 1);
        for (int d = 0; d < kDofCount; ++d) {
          std::printf(" %s=%g", GetDofInfo(d).name.data(), p[d]);
        }
        std::printf("\n");
      }
    }
    if (args.Has("--tab")) {
      const std::string tab = args.Get("--tab");
      if (tab != "release" && tab != "word" && tab != "phase" && tab != "timeline" &&
          tab != "lookalikes") {
        std::fputs("dactyl-editor: --tab must be release, word, phase, timeline or lookalikes\n",
                   stderr);
        return kExitUsage;
      }
      app.set_initial_tab(tab);
    }
    if (args.Has("--release-cell")) {
      const std::string cell = args.Get("--release-cell");
      const size_t comma = cell.find(',');
      const int from =
          comma == std::string::npos ? -1 : app.doc().alphabet().FindLetter(cell.substr(0, comma));
      const int to =
          comma == std::string::npos ? -1 : app.doc().alphabet().FindLetter(cell.substr(comma + 1));
      if (from < 0 || to < 0) {
        std::fprintf(stderr, "dactyl-editor: --release-cell wants two letters of %s, as A,B\n",
                     dir.c_str());
        return kExitUsage;
      }
      app.state().SelectReleaseCell(app.doc(), from, to, nullptr);
    }
    if (args.Has("--word")) app.word().SetText(args.Get("--word"));
    app.state().left_hand = args.Has("--left");
    if (args.Has("--export") && !app.StartWordExport(args.Get("--export"))) {
      return kExitProblems;
    }
    app.state().ghosts = args.Has("--ghosts");
    app.state().skeleton = args.Has("--skeleton");
    Window win;
    win.app = &app;
    glfwSetWindowUserPointer(window, &win);
    glfwSetKeyCallback(window, OnKey);
    glfwSetScrollCallback(window, OnScroll);
    glfwSetDropCallback(window, OnDrop);
    glfwSetWindowFocusCallback(window, OnFocus);

    app::InitImGui(window, data, 16);
    ImGuiIO& io = ImGui::GetIO();
    // Software GL draws a frame in 50-150 ms: a double click needs time to
    // show in two of them.
    io.MouseDoubleClickTime = 0.5f;

    double last = glfwGetTime();
    app.ViewportMouse(app::ReadMouse(window, 0));  // Where the pointer starts.
    std::vector<double> frame_cpu;                 // Seconds a frame, swap excluded.
    std::vector<double> ui_cpu;                    // Of which building the UI (no GL).
    std::vector<double> frame_wall;                // Seconds from a frame's start to the next's.
    double frame_start = 0, first_frame = 0;
    double review_wait = 0;  // Before the last frame of a scripted run.
    const bool exporting = args.Has("--export");
    for (int frame = 1;; ++frame) {
      // A scripted export ends on the frame after the export is written.
      if (exporting && frames_limit > frame && !app.frame_export().running()) frames_limit = frame;
      if (frame == frames_limit) {
        // A scripted run's last frame (its screenshot) shows the finished
        // collision check, however long it takes.
        const double wait_start = WallSeconds();
        app.FinishCollisionCheck();
        review_wait = WallSeconds() - wait_start;
      }
      const double cpu_start = ThreadCpuSeconds();
      const double wall_start = WallSeconds();
      if (frame > 1) {
        frame_wall.push_back(wall_start - frame_start - (frame == frames_limit ? review_wait : 0));
      }
      frame_start = wall_start;
      app::PollEvents(window);
      if (app.close_allowed()) break;
      if (glfwWindowShouldClose(window)) {
        if (frames_limit > 0 || app.RequestClose()) break;
        glfwSetWindowShouldClose(window, GLFW_FALSE);  // Ask first.
      }
      const double now = glfwGetTime();
      const float dt = frames_limit > 0 ? 1.f / 60 : float(now - last);
      last = now;
      int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      glfwGetWindowSize(window, &win_w, &win_h);

      app.ViewportMouse(app::ReadMouse(window, win.wheel));
      win.wheel = 0;

      app::NewImGuiFrame();
      const double ui_start = ThreadCpuSeconds();
      app.Frame(win_w, win_h, dt);
      ImGui::Render();
      ui_cpu.push_back(ThreadCpuSeconds() - ui_start);
      glfwSetWindowTitle(window, app.Title().c_str());
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fb_w, fb_h);
      glClearColor(0.92f, 0.92f, 0.92f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      app.DrawViewport(fb_w, fb_h);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      frame_cpu.push_back(ThreadCpuSeconds() - cpu_start);
      if (frame == 1) first_frame = WallSeconds() - open_start;
      if (frames_limit > 0 && frame >= frames_limit) {
        if (!app::SaveScreenshot(args.Get("--screenshot"), fb_w, fb_h)) {
          exit_code = kExitProblems;
        }
        break;
      }
      glfwSwapBuffers(window);
    }
    if (!frame_cpu.empty()) {
      std::sort(frame_cpu.begin(), frame_cpu.end());
      std::sort(ui_cpu.begin(), ui_cpu.end());
      std::printf(
          "frame CPU time (swap excluded): median %.2f ms, 90th percentile %.2f ms "
          "over %zu frames; building the UI: median %.2f ms; the rest is GL "
          "(on llvmpipe the driver shades vertices on this thread)\n",
          frame_cpu[frame_cpu.size() / 2] * 1000, frame_cpu[frame_cpu.size() * 9 / 10] * 1000,
          frame_cpu.size(), ui_cpu[ui_cpu.size() / 2] * 1000);
      std::sort(frame_wall.begin(), frame_wall.end());
      std::printf(
          "frame CPU time max %.2f ms; frame wall time (swap included): median "
          "%.2f ms, max %.2f ms; the first frame ended %.2f s after the alphabet "
          "began to open; waited %.2f s for the collision check before the last "
          "frame\n",
          frame_cpu.back() * 1000,
          frame_wall.empty() ? 0 : frame_wall[frame_wall.size() / 2] * 1000,
          frame_wall.empty() ? 0 : frame_wall.back() * 1000, first_frame, review_wait);
    }
    if (frames_limit < 0) {
      int w = 0, h = 0;
      glfwGetWindowSize(window, &w, &h);
      SaveWindowSize(w, h);
    }
  }  // The app's GL objects go before the context.
  app::CloseGlWindow(window);
  return exit_code;
}

}  // namespace

// Out of memory (or any other escape) ends with a message, not an abort.
int main(int argc, char** argv) {
  return dactyl::app::RunGuarded("dactyl-editor", Run, argc, argv);
}
