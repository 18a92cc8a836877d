// SPDX-License-Identifier: MIT
// Playback of the selected letter: play, pause, loop, step, scrub, speed;
// its phases as markers with the transition times and the DOF that set
// each.
#include <cstdio>
#include <string>

#include <algorithm>

#include "../app/editor_app.h"
#include "dactyl/motion/sample.h"
#include "dactyl/motion/timing.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

// The curves of the DOFs that move in the letter's gesture, each scaled to
// its limits, with the phases as markers and the playhead; a click scrubs.
void DrawCurves(const Timeline& timeline, EditorState& state, ImVec2 size) {
  if (timeline.keys.empty() || size.x < 50 || size.y < 20) return;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("curves", size);
  const float duration = std::max(timeline.Duration(), 1e-3f);
  if (ImGui::IsItemActive()) {
    state.time = std::clamp((ImGui::GetIO().MousePos.x - origin.x) / size.x, 0.f, 1.f) * duration;
    state.playing = false;
  }
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                      IM_COL32(250, 250, 250, 255));
  for (const TimelineKey& k : timeline.keys) {
    const float x = origin.x + k.time / duration * size.x;
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y),
                  k.stop ? IM_COL32(150, 150, 160, 255) : IM_COL32(210, 210, 215, 255));
  }
  constexpr int kSamples = 120;
  Phase first, pose;
  SampleTimeline(timeline, 0, &first);
  for (int d = 0; d < kDofCount; ++d) {
    float lo = 1e9f, hi = -1e9f;
    for (const TimelineKey& k : timeline.keys) {
      lo = std::min(lo, k.pose[d]);
      hi = std::max(hi, k.pose[d]);
    }
    if (hi - lo < 1 && d != state.hovered_dof) continue;  // Still DOF.
    const DofInfo& info = GetDofInfo(d);
    const bool hovered = d == state.hovered_dof;
    const ImU32 color =
        hovered ? IM_COL32(20, 90, 230, 255)
                : IM_COL32(60 + (d * 37) % 150, 90 + (d * 53) % 120, 100 + (d * 29) % 130, 170);
    ImVec2 previous;
    for (int i = 0; i <= kSamples; ++i) {
      const float t = duration * i / kSamples;
      SampleTimeline(timeline, t, &pose);
      const float v = (pose[d] - info.min) / (info.max - info.min);
      const ImVec2 p(origin.x + size.x * i / kSamples, origin.y + size.y * (1 - v));
      if (i > 0) draw->AddLine(previous, p, color, hovered ? 2.5f : 1.2f);
      previous = p;
    }
  }
  const float x = origin.x + std::min(state.time / duration, 1.f) * size.x;
  draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + size.y), IM_COL32(230, 120, 0, 255), 2);
}

}  // namespace

void DrawLetterTimeline(EditorApp& app) {
  EditorState& state = app.state();
  const Timeline& timeline = app.letter_timeline();
  const Letter* letter = app.doc().FindLetter(state.letter);
  if (ImGui::Button(state.playing ? "Pause" : "Play")) state.playing = !state.playing;
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &state.loop);
  ImGui::SameLine();
  if (ImGui::Button("|<")) state.time = 0;
  // Step from phase to phase (stops playback, shows the phase itself).
  const int phases = letter != nullptr ? static_cast<int>(letter->gesture.phases.size()) : 0;
  ImGui::SameLine();
  if (ImGui::ArrowButton("previous phase", ImGuiDir_Left) && phases > 0) {
    state.playing = false;
    state.time = 0;
    state.phase = std::max(state.phase - 1, 0);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Previous phase");
  ImGui::SameLine();
  if (ImGui::ArrowButton("next phase", ImGuiDir_Right) && phases > 0) {
    state.playing = false;
    state.time = 0;
    state.phase = std::min(state.phase + 1, phases - 1);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Next phase");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  ImGui::SliderFloat("##speed", &state.speed, 0.1f, 3.f, "speed %.2fx");
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderFloat("##time", &state.time, 0, std::max(timeline.Duration(), 0.01f), "%.3f s");
  if (letter != nullptr && letter->loaded && letter->gesture.phases.size() >= 2) {
    const Gesture& g = letter->gesture;
    const TimingSettings& timing = app.doc().alphabet().timing;
    std::string line;
    for (size_t p = 0; p + 1 < g.phases.size(); ++p) {
      int limiting = -1;
      const float t = TransitionDuration(g.phases[p], g.phases[p + 1], timing, &limiting);
      char part[96];
      std::snprintf(part, sizeof part, "%zu→%zu %.0f ms (%s)   ", p + 1, p + 2, t * 1000,
                    limiting < 0 ? "floor" : GetDofInfo(limiting).name.data());
      line += part;
    }
    ImGui::TextWrapped("%s", line.c_str());
  }
  DrawCurves(timeline, state,
             ImVec2(ImGui::GetContentRegionAvail().x, ImGui::GetContentRegionAvail().y - 4));
}

}  // namespace dactyl::editor
