// SPDX-License-Identifier: MIT
// dactyl-play: the paper's application. Spells text with the 3D hand in a
// window; typed letters are appended and spelled; the hand can be turned to
// test a letter from any side. `dactyl-play --help` lists the keys.
#include <epoxy/gl.h>
// GLFW after the GL loader.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dactyl/app/app_window.h"
#include "dactyl/app/camera_mouse.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/main_guard.h"
#include "dactyl/app/options.h"
#include "dactyl/app/player_state.h"
#include "dactyl/app/text_input.h"
#include "dactyl/app/text_strip.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/hand_renderer.h"
#include "dactyl/gl/offscreen_target.h"
#include "dactyl/gl/text_raster.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/model/forward_kinematics.h"

namespace {

using namespace dactyl;

constexpr const char* kHelp = R"(Usage: dactyl-play [OPTIONS] [TEXT...]

Spells TEXT with a 3D hand. Letters typed in the window are appended and
spelled as they come.

Options:
  --alphabet DIR      alphabet folder or bundled name (default: international)
  --file FILE         spell the UTF-8 text in FILE
  --speed S           speed factor (default 1; 0.1..10)
  --view NAME         viewer (default), signer, side or top
  --left              start with a left hand (mirrored; F8 switches)
  --mesh KIND         skin (default: the skinned hand) or segments (F9 switches)
  --hand FILE.glb     a rigged glTF hand instead of the bundled skin
  --hand-map FILE     how its joints sit on the model (docs/file-formats.md)
  --fullscreen        start in full screen
  --size WxH          window size (default 1280x800)
  --samples N         multisampling: 0 (off), 2, 4, 8 (default) or 16 samples a
                      pixel; 0 draws faster on a machine without a GPU
  --frames N          run N frames (at a fixed 1/60 s each), then exit
  --screenshot FILE   with --frames: save the last frame as a PNG
  --data DIR          folder holding alphabets/ and assets/

Keys and mouse:
  typing              append letters, spaces and punctuation
  Backspace / Delete  remove the last character / clear the text
  F1                  show or hide the help
  F2 F3 F4 F5         viewer's, signer's, side and top view
  F6                  pause or resume
  F7                  restart from the beginning
  F8                  left or right hand (the left is the right mirrored)
  F9                  skinned hand or rigid segments
  Page Up / Page Down faster / slower
  F11, Alt+Enter      full screen or windowed
  Esc                 leave full screen, or quit
  left drag           turn the hand    right or middle drag  pan    wheel  zoom
)";

constexpr const char* kHelpLine =
    "type to spell  ·  F1 help  ·  F2–F5 views  ·  F6 pause  ·  F7 restart  ·  "
    "F8 left/right hand  ·  F9 skin/segments  ·  PgUp/PgDn speed";

struct App {
  app::PlayerState* state = nullptr;
  gl::Camera camera;
  gl::View view = gl::View::kViewer;  // The last preset chosen.
  GLFWwindow* window = nullptr;
  bool show_help = false;
  bool left_hand = false;  // Mirrored.
  bool segments = false;   // The rigid segments instead of the skin.
  bool has_skin = false;
  bool fullscreen = false;
  int windowed_x = 100, windowed_y = 100, windowed_w = 1280, windowed_h = 800;
  app::CameraMouse mouse;
  float wheel = 0;  // Scroll steps since the last frame.
};

App* AppOf(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

void SetFullscreen(App& app, bool on) {
  if (on == app.fullscreen) return;
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  if (on && monitor != nullptr) {
    glfwGetWindowPos(app.window, &app.windowed_x, &app.windowed_y);
    glfwGetWindowSize(app.window, &app.windowed_w, &app.windowed_h);
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    glfwSetWindowMonitor(app.window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
    app.fullscreen = true;
  } else if (!on) {
    glfwSetWindowMonitor(app.window, nullptr, app.windowed_x, app.windowed_y, app.windowed_w,
                         app.windowed_h, 0);
    app.fullscreen = false;
  }
}

void SetView(App& app, gl::View view) {
  app.view = view;
  app.camera.SetView(view);
}

void OnChar(GLFWwindow* w, unsigned int codepoint) {
  if (ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeyAlt) return;
  char utf8[5] = {};
  if (codepoint < 0x80) {
    utf8[0] = char(codepoint);
  } else if (codepoint < 0x800) {
    utf8[0] = char(0xC0 | codepoint >> 6);
    utf8[1] = char(0x80 | (codepoint & 0x3F));
  } else if (codepoint < 0x10000) {
    utf8[0] = char(0xE0 | codepoint >> 12);
    utf8[1] = char(0x80 | (codepoint >> 6 & 0x3F));
    utf8[2] = char(0x80 | (codepoint & 0x3F));
  } else {
    utf8[0] = char(0xF0 | codepoint >> 18);
    utf8[1] = char(0x80 | (codepoint >> 12 & 0x3F));
    utf8[2] = char(0x80 | (codepoint >> 6 & 0x3F));
    utf8[3] = char(0x80 | (codepoint & 0x3F));
  }
  AppOf(w)->state->Append(utf8);
}

void OnKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  App& app = *AppOf(w);
  switch (key) {
    case GLFW_KEY_BACKSPACE:
      app.state->Backspace();
      break;
    case GLFW_KEY_DELETE:
      app.state->Clear();
      break;
    case GLFW_KEY_F1:
      app.show_help = !app.show_help;
      break;
    case GLFW_KEY_F2:
      SetView(app, gl::View::kViewer);
      break;
    case GLFW_KEY_F3:
      SetView(app, gl::View::kSigner);
      break;
    case GLFW_KEY_F4:
      SetView(app, gl::View::kSide);
      break;
    case GLFW_KEY_F5:
      SetView(app, gl::View::kTop);
      break;
    case GLFW_KEY_F6:
      if (action == GLFW_PRESS) app.state->TogglePause();
      break;
    case GLFW_KEY_F7:
      app.state->Restart();
      break;
    case GLFW_KEY_F8:
      if (action == GLFW_PRESS) app.left_hand = !app.left_hand;
      break;
    case GLFW_KEY_F9:
      if (action == GLFW_PRESS && app.has_skin) app.segments = !app.segments;
      break;
    case GLFW_KEY_PAGE_UP:
      app.state->ScaleSpeed(1.25f);
      break;
    case GLFW_KEY_PAGE_DOWN:
      app.state->ScaleSpeed(0.8f);
      break;
    case GLFW_KEY_F11:
      if (action == GLFW_PRESS) SetFullscreen(app, !app.fullscreen);
      break;
    case GLFW_KEY_ENTER:
      if ((mods & GLFW_MOD_ALT) && action == GLFW_PRESS) {
        SetFullscreen(app, !app.fullscreen);
      } else if (!(mods & GLFW_MOD_ALT)) {
        app.state->Append(" ");
      }
      break;
    case GLFW_KEY_ESCAPE:
      if (app.fullscreen) {
        SetFullscreen(app, false);
      } else {
        glfwSetWindowShouldClose(w, GLFW_TRUE);
      }
      break;
    default:
      break;
  }
}

void OnScroll(GLFWwindow* w, double, double dy) { AppOf(w)->wheel += float(dy); }

void DrawOverlay(App& app, int width, int height, float scale, ImFont* text_font) {
  app::PlayerState& state = *app.state;
  Phase pose;
  const int current = state.Sample(&pose).letter;
  if (text_font != nullptr) ImGui::PushFont(text_font);
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(float(width), 0));
  ImGui::SetNextWindowBgAlpha(0.82f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  ImGui::Begin("text", nullptr, flags);
  if (state.text().empty()) {
    ImGui::TextColored(ImVec4(0.45f, 0.47f, 0.5f, 1), "Type to spell...");
  } else {
    // A click on a letter jumps to its hold.
    const app::TextStripPointer pointer =
        app::DrawTextStrip(state.text(), state.spelled(), current, float(width) - 16 * scale);
    if (pointer.clicked >= 0) {
      state.Seek(state.spelled().timeline.letters[pointer.clicked].hold_start);
    }
  }
  ImGui::End();
  if (text_font != nullptr) ImGui::PopFont();

  ImGui::SetNextWindowPos(ImVec2(0, float(height)), 0, ImVec2(0, 1));
  ImGui::SetNextWindowSize(ImVec2(float(width), 0));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("status", nullptr, flags);
  ImGui::Text("%s  ·  speed %.2f×  ·  view: %s  ·  %s hand%s", kHelpLine, state.speed(),
              std::string(gl::ViewName(app.view)).c_str(), app.left_hand ? "left" : "right",
              state.paused() ? "  ·  PAUSED" : "");
  ImGui::End();

  if (app.show_help) {
    ImGui::SetNextWindowPos(ImVec2(width * 0.5f, height * 0.5f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::Begin("Help", &app.show_help,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted(kHelp + std::string(kHelp).find("Keys and mouse"));
    ImGui::End();
  }
}

int Run(int argc, char** argv) {
  using namespace dactyl::app;
  Args args;
  if (!ParseArgs(argc, argv, 1,
                 {"--alphabet", "--data", "--file", "--text", "--speed", "--view", "--size",
                  "--frames", "--screenshot", "--mesh", "--hand", "--hand-map", "--samples"},
                 {"--left", "--fullscreen"}, &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  std::string text;
  if (!GatherText(args, 0, &text)) return kExitProblems;
  float speed = 1;
  int frames_limit = -1;
  int width = 1280, height = 800;
  std::optional<gl::View> view;
  constexpr const char* kProgram = "dactyl-play";
  if (!SpeedOption(args, &speed, kProgram) || !FramesOption(args, &frames_limit, kProgram) ||
      !SizeOption(args, 160, 160, &width, &height, kProgram) ||
      !ViewOption(args, &view, kProgram)) {
    return kExitUsage;
  }
  app::HandMeshChoice hand_mesh;
  int samples = app::kDefaultSamples;
  if (!app::HandMeshOptions(args, &hand_mesh, kProgram) ||
      !app::SamplesOption(args, &samples, kProgram)) {
    return kExitUsage;
  }
  App app;
  if (view) SetView(app, *view);

  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.Get("--alphabet", "international"), data);
  const std::optional<Alphabet> alphabet = LoadAlphabetOrReport(dir);
  if (!alphabet) return kExitProblems;
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  const std::optional<app::HandMeshes> hand = LoadHandMeshesOrReport(*model, data, hand_mesh);
  if (!hand) return kExitProblems;
  app.segments = hand->segments_drawn;
  app.has_skin = hand->skin.has_value();

  app.window = app::OpenGlWindow("dactyl-play", width, height, "Dactyl", samples);
  if (app.window == nullptr) return kExitProblems;
  glfwSwapInterval(frames_limit > 0 ? 0 : 1);

  app::PlayerState state(*alphabet, speed);
  state.SetText(text);
  app.state = &state;
  glfwSetWindowUserPointer(app.window, &app);
  glfwSetCharCallback(app.window, OnChar);
  glfwSetKeyCallback(app.window, OnKey);
  glfwSetScrollCallback(app.window, OnScroll);

  ImFont* text_font = nullptr;
  const float scale = app::InitImGui(app.window, data, 17, 34, &text_font);
  ImGuiIO& io = ImGui::GetIO();

  // Destroyed before the window: its GL objects need the context.
  auto renderer = std::make_unique<gl::HandRenderer>();
  const Problems drawing = renderer->Init(*model, hand->segments, hand->skin_or_null());
  if (drawing.HasErrors()) {
    std::fprintf(stderr, "dactyl-play: %s\n", drawing.ToString().c_str());
    return kExitProblems;
  }
  if (args.Has("--fullscreen")) SetFullscreen(app, true);
  gl::RenderOptions options;
  app.left_hand = args.Has("--left");
  std::vector<Transform> nodes(model->node_count());
  Phase pose;
  double last = glfwGetTime();
  int frame = 0;
  int exit_code = kExitOk;
  while (!glfwWindowShouldClose(app.window)) {
    app::PollEvents(app.window);
    const double now = glfwGetTime();
    state.Advance(frames_limit > 0 ? 1.f / 60 : float(now - last));
    last = now;

    int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
    glfwGetFramebufferSize(app.window, &fb_w, &fb_h);
    glfwGetWindowSize(app.window, &win_w, &win_h);
    app.mouse.Apply(app::ReadMouse(app.window, app.wheel), !io.WantCaptureMouse, float(win_h),
                    &app.camera);
    app.wheel = 0;

    state.Sample(&pose);
    ComputeForwardKinematics(*model, pose, nodes.data(), static_cast<int>(nodes.size()));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    options.mirror = app.left_hand;
    options.segments = app.segments;
    renderer->Draw(nodes.data(), app.camera, fb_w, fb_h, options);

    app::NewImGuiFrame();
    DrawOverlay(app, win_w, win_h, scale, text_font);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    ++frame;
    if (frames_limit > 0 && frame >= frames_limit) {
      if (!app::SaveScreenshot(args.Get("--screenshot"), fb_w, fb_h)) {
        exit_code = kExitProblems;
      }
      break;
    }
    glfwSwapBuffers(app.window);
  }
  renderer.reset();
  app::CloseGlWindow(app.window);
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) { return dactyl::app::RunGuarded("dactyl-play", Run, argc, argv); }
