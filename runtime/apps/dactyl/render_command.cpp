// SPDX-License-Identifier: MIT
// dactyl render DIR: headless images of the hand (EGL, no X server): one
// frame, a PNG sequence, an animated GIF, a video or an alphabet's contact
// sheet.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "dactyl/app/framing.h"
#include "dactyl/app/load_report.h"
#include "dactyl/app/output_caps.h"
#include "dactyl/app/pose_renderer.h"
#include "dactyl/app/strip_image.h"
#include "dactyl/app/text_input.h"
#include "dactyl/gl/camera.h"
#include "dactyl/gl/gif_writer.h"
#include "dactyl/gl/text_raster.h"
#include "dactyl/gl/video_writer.h"
#include "dactyl/io/alphabet_io.h"
#include "dactyl/io/data_paths.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/speller.h"
#include "interrupt.h"
#include "output_files.h"
#include "progress_line.h"

namespace dactyl::cli {
namespace {

constexpr const char* kHelp = R"(Usage: dactyl render DIR [TEXT] [OPTIONS]

Renders the hand without any display (EGL on Mesa's surfaceless platform;
on Windows, a hidden window). TEXT (or --text, or --file) is spelled with
the alphabet in DIR.

Outputs (at least one; --frames, --gif and --video may be asked at once and
share every frame):
  --out FILE.png          one frame at --time (default: the first letter's hold)
  --frames FOLDER         a PNG sequence of the whole text at --fps
  --gif FILE.gif          an animated GIF of the whole text at --fps
  --video FILE.mp4|.webm  a video of the whole text at --fps: H.264 in MP4 or
                          VP9 in WebM (the size must be even)
  --contact-sheet FILE.png  every letter's hold phase in a labelled grid

Options:
  --text TEXT             the text to spell
  --file FILE             spell the UTF-8 text in FILE
  --time SECONDS          time of the --out frame
  --view NAME             viewer (default: facing the palm), signer, side, top
  --yaw DEG, --pitch DEG  turn the camera from the chosen view
  --size WxH              image size (default 480x480; contact-sheet cells 240)
  --fps N                 frames per second for --frames, --gif and --video
                          (default 25)
  --speed S               spelling speed factor (default 1)
  --strip                 draw the letter strip across the top of each frame
                          (--out, --frames, --gif, --video), as the player does
  --skeleton              draw bones, joints and joint axes over the hand
  --left                  a left hand (mirrored)
  --mesh KIND             skin (default: the skinned hand) or segments (the rigid
                          segments of the paper's hand)
  --hand FILE.glb         draw a rigged glTF hand instead of the bundled skin
  --hand-map FILE.json    how that hand's joints sit on the model (docs/file-formats.md)
  --data DIR              folder holding alphabets/ and assets/

Limits, checked before anything is rendered: --frames, --gif and --video
write at most 100,000 frames (66 minutes of spelling at 25 fps; at 480x480
about 40 minutes of rendering and 1 GB of GIF); a contact sheet holds at most
64 Mpixels (26 letters in cells of up to about 1500 pixels). Outputs end in
.png (--out, --contact-sheet), .gif or .mp4/.webm and never replace a file of
the alphabet read. A GIF or a video is written to a temporary file and moved
into place when whole: a full disk or an error leaves nothing under its name.
Ctrl+C or SIGTERM stops a render between frames and removes the unfinished
GIF and video (status 130 or 143; frames already written to --frames stay).
)";

struct Size {
  int width = 480, height = 480;
};

// The file of frame `f` of a --frames sequence.
std::string FramePath(const std::string& folder, int f) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%05d.png", f);
  return folder + name;
}

// True when the gesture's leading phases move the hand itself (J, Z), not
// only the fingers on their way into the handshape.
bool TracesAPath(const Gesture& g) {
  const Dof placement[] = {Dof::kHandTx, Dof::kHandTy, Dof::kHandY, Dof::kWristZ, Dof::kWristX};
  for (int p = 0; p < g.HoldIndex(); ++p) {
    for (Dof d : placement) {
      if (g.phases[p][d] != g.Hold()[d]) return true;
    }
  }
  return false;
}

// The grid of a contact sheet of `letters` cells of `cell` pixels: a title
// row, then the cells with `gap` pixels around each.
struct SheetLayout {
  SheetLayout(int letters, int cell)
      : columns(std::max(1, static_cast<int>(std::ceil(std::sqrt(letters * 1.6))))),
        rows((letters + columns - 1) / columns),
        header(cell / 5),
        width(int64_t{columns} * (cell + gap) + gap),
        height(header + int64_t{rows} * (cell + gap) + gap) {}
  static constexpr int gap = 4;
  int columns, rows, header;
  int64_t width, height;  // Checked against kMaxSheetPixels before use.
};

gl::Image ContactSheet(const Alphabet& alphabet, const HandModel& model,
                       HeadlessPoseRenderer& renderer, const gl::Camera& camera,
                       const gl::RenderOptions& options, int cell, const gl::TextRasterizer& font,
                       const std::string& title) {
  const int n = static_cast<int>(alphabet.letters.size());
  const SheetLayout layout(n, cell);
  const int columns = layout.columns, header = layout.header, gap = layout.gap;
  gl::Image sheet(static_cast<int>(layout.width), static_cast<int>(layout.height), 0xf4f4f2ff);
  font.Draw(title, gap + 6, header / 5, header * 0.45f, 0x202428ff, &sheet);
  ProgressLine progress("rendering letter");
  for (int i = 0; i < n && !Interrupted(); ++i) {
    const Letter& letter = alphabet.letters[i];
    const int x = gap + (i % columns) * (cell + gap);
    const int y = header + gap + (i / columns) * (cell + gap);
    gl::Image image(cell, cell, 0xddddddff);
    if (letter.loaded) {
      // Each cell frames its own handshape, so letters held low or
      // sideways stay in view.
      gl::Camera framed = camera;
      FrameHand(model, letter.gesture.Hold(), options.mirror, &framed);
      image = renderer.Render(letter.gesture.Hold(), framed, options);
    }
    const float size = cell * 0.16f;
    font.Draw(letter.name, 8, 4, size, 0x1a1d22ff, &image);
    if (!letter.loaded) {
      font.Draw("failed to load", 8, cell / 2, cell * 0.08f, 0xaa2020ff, &image);
    } else if (TracesAPath(letter.gesture)) {
      font.Draw("moves", cell - font.Measure("moves", cell * 0.08f) - 8, 8, cell * 0.08f,
                0x3a4a7aff, &image);
    }
    gl::Blit(image, x, y, &sheet);
    progress.Update(i + 1, n);
  }
  return sheet;
}

}  // namespace

int RunRender(int argc, char** argv) {
  Args args;
  if (!ParseArgs(argc, argv, 2,
                 {"--data", "--text", "--file", "--out", "--frames", "--gif", "--video",
                  "--contact-sheet", "--time", "--view", "--yaw", "--pitch", "--size", "--fps",
                  "--speed", "--mesh", "--hand", "--hand-map"},
                 {"--skeleton", "--left", "--strip"}, &args)) {
    return kExitUsage;
  }
  if (args.help) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const bool animated = args.Has("--frames") || args.Has("--gif") || args.Has("--video");
  const bool any_output = animated || args.Has("--out") || args.Has("--contact-sheet");
  if (args.positional.empty() || args.positional.size() > 2 || !any_output) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  Size size;
  int fps = 25;
  float speed = 1, time = -1, yaw = 0, pitch = 0;
  std::optional<gl::View> view;
  if (!SizeOption(args, 16, 16, &size.width, &size.height, "dactyl") ||
      !FpsOption(args, 120, &fps, "dactyl") || !SpeedOption(args, &speed, "dactyl") ||
      !ViewOption(args, &view, "dactyl") || !NumberOption(args, "--time", 0, 1e6f, &time) ||
      !NumberOption(args, "--yaw", -360, 360, &yaw) ||
      !NumberOption(args, "--pitch", -89, 89, &pitch)) {
    return kExitUsage;
  }
  HandMeshChoice hand_mesh;
  if (!HandMeshOptions(args, &hand_mesh, "dactyl")) return kExitUsage;
  if ((args.Has("--out") && !CheckExtension(args.Get("--out"), {".png"})) ||
      (args.Has("--contact-sheet") && !CheckExtension(args.Get("--contact-sheet"), {".png"})) ||
      (args.Has("--gif") && !CheckExtension(args.Get("--gif"), {".gif"})) ||
      (args.Has("--video") && !CheckExtension(args.Get("--video"), {".mp4", ".webm"}))) {
    return kExitUsage;
  }
  const bool strip = args.Has("--strip");
  if (strip && args.Has("--contact-sheet")) {
    std::fputs(
        "dactyl: --strip draws the text over --out, --frames, --gif and --video frames; "
        "a contact sheet has no text to show: render it on its own\n",
        stderr);
    return kExitUsage;
  }
  if (args.Has("--video") && (size.width % 2 != 0 || size.height % 2 != 0)) {
    std::fprintf(stderr, "dactyl: --video: the size must be even (4:2:0 video), not %dx%d\n",
                 size.width, size.height);
    return kExitUsage;
  }
  if (args.Has("--frames") && !CheckFolder("--frames", args.Get("--frames"))) {
    return kExitProblems;
  }
  gl::Camera camera;
  if (view) camera.SetView(*view);
  camera.set_yaw(camera.yaw() + yaw);
  camera.set_pitch(camera.pitch() + pitch);
  gl::RenderOptions options;
  options.skeleton = options.joint_axes = args.Has("--skeleton");
  options.mirror = args.Has("--left");

  std::string text;
  if (!GatherText(args, 1, &text)) return kExitProblems;

  const std::string data = FindDataDir(args.Get("--data"));
  const std::string dir = ResolveAlphabetDir(args.positional[0], data);
  const std::optional<Alphabet> alphabet = LoadAlphabetOrReport(dir);
  if (!alphabet) return kExitProblems;
  const AlphabetFiles own_files(dir, *alphabet);
  for (const char* flag : {"--out", "--contact-sheet", "--gif", "--video"}) {
    if (args.Has(flag) && !own_files.CheckNotOverwritten(flag, args.Get(flag))) {
      return kExitProblems;
    }
  }
  SpellOptions spell_options;
  spell_options.speed = speed;
  const SpellResult spelled = Spell(text, *alphabet, spell_options);
  for (const SkippedText& s : spelled.skipped) {
    std::fprintf(stderr, "%s\n", SkippedTextLine(text, s).c_str());
  }
  const Timeline& timeline = spelled.timeline;
  int frame_count = 0;
  if (animated) {
    const char* flag = args.Has("--frames") ? "--frames" : args.Has("--gif") ? "--gif" : "--video";
    if (!CheckFrameCount(flag, timeline.Duration(), fps, "frames")) return kExitProblems;
    frame_count = static_cast<int>(FrameCount(timeline.Duration(), fps));
  }
  const bool sheet = args.Has("--contact-sheet");
  Size render_size = size;
  if (sheet) {
    if (!args.Has("--size")) render_size = {240, 240};
    const int letters = static_cast<int>(alphabet->letters.size());
    const SheetLayout layout(letters, render_size.width);
    if (!CheckSheetPixels(layout.width, layout.height, letters, render_size.width)) {
      return kExitProblems;
    }
  }
  const std::string folder = args.Get("--frames");
  if (args.Has("--frames")) {
    for (int f = 0; f < frame_count; ++f) {
      if (!own_files.CheckNotOverwritten("--frames", FramePath(folder, f))) return kExitProblems;
    }
  }
  const std::optional<HandModel> model = LoadHandOrReport(data);
  if (!model) return kExitProblems;
  const std::optional<HandMeshes> hand = LoadHandMeshesOrReport(*model, data, hand_mesh);
  if (!hand) return kExitProblems;
  options.segments = hand->segments_drawn;

  gl::TextRasterizer font;
  if (sheet || strip) {
    const std::string font_path = gl::FindDefaultFont(data);
    const Problems font_problems = font_path.empty() ? Problems() : font.Load(font_path);
    if (font_path.empty() || font_problems.HasErrors()) {
      std::fprintf(stderr, "dactyl: no font for the %s (install fonts-dejavu-core)%s%s\n",
                   sheet ? "labels" : "letter strip", font_problems.HasErrors() ? ": " : "",
                   font_problems.HasErrors() ? font_problems.ToString().c_str() : "");
      return kExitProblems;
    }
  }
  // With --strip the hand is drawn below the band, so the frames keep --size.
  std::optional<app::StripBand> band;
  if (strip) {
    band.emplace(font, text, spelled, size.width, size.height);
    render_size.height = band->hand_height();
  }

  HeadlessPoseRenderer renderer;
  const Problems started = renderer.Create(*model, hand->segments, hand->skin_or_null(),
                                           render_size.width, render_size.height);
  if (started.HasErrors()) {
    std::fprintf(stderr, "dactyl: cannot render: %s\n", started.begin()->message.c_str());
    return kExitProblems;
  }
  // The animated files are started before anything is rendered: an
  // unwritable path fails at once, not after the other outputs.
  // Each with the frames it takes: a video one fewer (VideoFrameCount).
  std::vector<std::pair<std::unique_ptr<gl::FrameWriter>, int>> writers;
  if (args.Has("--gif")) {
    auto gif = std::make_unique<gl::GifWriter>();
    if (!ReportProblems(gif->Open(args.Get("--gif"), size.width, size.height,
                                  static_cast<int>(std::lround(100.f / fps))))) {
      return kExitProblems;
    }
    writers.emplace_back(std::move(gif), frame_count);
  }
  if (args.Has("--video")) {
    auto video = std::make_unique<gl::VideoWriter>();
    if (!ReportProblems(video->Open(args.Get("--video"), size.width, size.height, fps))) {
      return kExitProblems;
    }
    writers.emplace_back(std::move(video),
                         static_cast<int>(app::VideoFrameCount(timeline.Duration(), fps)));
  }
  CatchInterrupts();

  if (sheet) {
    const std::string view_name = args.Get("--view", "viewer");
    const std::string title =
        alphabet->name + " — hold phases, " +
        (view_name == "viewer" || view_name == "signer" ? view_name + "'s view"
                                                        : view_name + " view");
    // Closer than a single frame: each cell shows one handshape.
    gl::Camera sheet_camera = camera;
    sheet_camera.set_distance(camera.distance() * 0.8f);
    const gl::Image image = ContactSheet(*alphabet, *model, renderer, sheet_camera, options,
                                         render_size.width, font, title);
    if (Interrupted()) return ReportInterrupted(args.Get("--contact-sheet") + " not written");
    if (!ReportProblems(gl::WritePng(args.Get("--contact-sheet"), image))) return kExitProblems;
    std::printf("wrote %s (%dx%d, %zu letters)\n", args.Get("--contact-sheet").c_str(), image.width,
                image.height, alphabet->letters.size());
  }

  // The frame at `time`, the strip over it when asked.
  Phase pose;
  TimelineSampler sampler(timeline);
  auto frame_at = [&](float at) {
    const TimelineSample sample = sampler.Sample(at, &pose);
    gl::Image image = renderer.Render(pose, camera, options);
    return band ? band->Compose(image, sample.letter) : image;
  };
  if (args.Has("--out")) {
    if (Interrupted()) return ReportInterrupted(args.Get("--out") + " not written");
    if (time < 0 && !timeline.letters.empty()) {
      const TimelineLetter& first = timeline.letters.front();
      time = (first.hold_start + first.hold_end) / 2;
    }
    if (!ReportProblems(gl::WritePng(args.Get("--out"), frame_at(std::max(time, 0.f))))) {
      return kExitProblems;
    }
    std::printf("wrote %s\n", args.Get("--out").c_str());
  }
  if (!animated) return kExitOk;

  // Each frame once, to every animated output; the time spent drawing and
  // the time spent encoding are counted apart (docs/benchmarks.md).
  using Clock = std::chrono::steady_clock;
  double render_seconds = 0, encode_seconds = 0;
  // As many frames as the longest output takes (a video alone: one fewer).
  int rendered = args.Has("--frames") ? frame_count : 0;
  for (const auto& writer : writers) rendered = std::max(rendered, writer.second);
  ProgressLine progress("rendering frame");
  for (int f = 0; f < rendered; ++f) {
    // The writers remove their temporary files when they are not finished.
    if (Interrupted()) {
      std::string what = args.Has("--frames")
                             ? "stopped after " + std::to_string(f) + " of " +
                                   std::to_string(frame_count) + " frames in " + folder
                             : "stopped";
      for (const char* flag : {"--gif", "--video"}) {
        if (args.Has(flag)) what += "; " + args.Get(flag) + " not written";
      }
      return ReportInterrupted(what);
    }
    const Clock::time_point begin = Clock::now();
    const gl::Image image = frame_at(f / static_cast<float>(fps));
    const Clock::time_point drawn = Clock::now();
    render_seconds += std::chrono::duration<double>(drawn - begin).count();
    if (args.Has("--frames") && !ReportProblems(gl::WritePng(FramePath(folder, f), image))) {
      return kExitProblems;
    }
    for (const auto& writer : writers) {
      if (f < writer.second && !ReportProblems(writer.first->AddFrame(image))) {
        return kExitProblems;
      }
    }
    encode_seconds += std::chrono::duration<double>(Clock::now() - drawn).count();
    progress.Update(f + 1, rendered);
  }
  const Clock::time_point finishing = Clock::now();
  for (const auto& writer : writers) {
    if (!ReportProblems(writer.first->Finish())) return kExitProblems;
  }
  encode_seconds += std::chrono::duration<double>(Clock::now() - finishing).count();
  if (args.Has("--frames")) std::printf("wrote %d frames to %s\n", frame_count, folder.c_str());
  if (args.Has("--gif")) {
    std::printf("wrote %s (GIF, %dx%d, %d frames at %d fps, %.3f s spelled at speed %.2fx)\n",
                args.Get("--gif").c_str(), size.width, size.height, frame_count, fps,
                timeline.Duration(), speed);
  }
  if (args.Has("--video")) {
    const std::string& path = args.Get("--video");
    std::printf("wrote %s (%s, %dx%d, %d frames at %d fps, %.3f s spelled at speed %.2fx)\n",
                path.c_str(), gl::VideoCodecName(*gl::VideoCodecFor(path)), size.width, size.height,
                writers.back().second, fps, timeline.Duration(), speed);
  }
  // Frames a second of each stage, as if it ran alone.
  std::printf("rendered %d frames: drawing %.1f frames/s, writing %.1f frames/s\n", rendered,
              rendered / std::max(render_seconds, 1e-9), rendered / std::max(encode_seconds, 1e-9));
  return kExitOk;
}

}  // namespace dactyl::cli
