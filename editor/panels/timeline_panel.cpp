// SPDX-License-Identifier: MIT
// Playback of the selected letter: play, pause, loop, step, scrub, speed;
// its phases as markers with the transition times and the DOF that set
// each.
#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "dactyl/timing.h"
#include "panels.h"

namespace dactyl::editor {

void DrawTimelinePanel(EditorApp& app, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("Timeline", nullptr, kPanelFlags);
  EditorState& state = app.state();
  const Timeline& timeline = app.letter_timeline();
  const Letter* letter = app.doc().FindLetter(state.letter);
  if (ImGui::Button(state.playing ? "Pause" : "Play")) state.playing = !state.playing;
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &state.loop);
  ImGui::SameLine();
  if (ImGui::Button("|<")) state.time = 0;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("speed", &state.speed, 0.1f, 3.f, "%.2fx");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderFloat("##time", &state.time, 0, std::max(timeline.Duration(), 0.01f),
                     "%.3f s");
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
  ImGui::End();
}

}  // namespace dactyl::editor
