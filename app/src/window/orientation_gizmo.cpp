// SPDX-License-Identifier: MIT
#include "dactyl/app/orientation_gizmo.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace dactyl::app {

std::array<GizmoAxis, 3> OrientationAxes(const gl::Camera& camera, bool mirrored) {
  const glm::mat4 view = camera.ViewMatrix();
  auto axis = [&](const char* label, glm::vec3 d) {
    const glm::vec4 e = view * glm::vec4(d, 0);
    return GizmoAxis{label, e.x, -e.y, e.z};
  };
  return {axis("up", {0, 1, 0}), axis("thumb", {mirrored ? -1.f : 1.f, 0, 0}),
          axis("viewer", {0, 0, 1})};
}

void DrawOrientationGizmo(ImDrawList* draw, const gl::Camera& camera, bool mirrored, float x,
                          float y, float size) {
  std::array<GizmoAxis, 3> axes = OrientationAxes(camera, mirrored);
  std::sort(axes.begin(), axes.end(),
            [](const GizmoAxis& a, const GizmoAxis& b) { return a.depth < b.depth; });
  const ImVec2 centre(x + size / 2, y + size / 2);
  const float r = size * 0.32f;
  draw->AddCircleFilled(centre, size / 2, IM_COL32(255, 255, 255, 150), 32);
  for (const GizmoAxis& a : axes) {
    ImU32 color = IM_COL32(60, 150, 70, 255);                      // up
    if (a.label[0] == 't') color = IM_COL32(200, 70, 60, 255);     // thumb
    if (a.label[0] == 'v') color = IM_COL32(60, 100, 200, 255);    // viewer
    if (a.depth < 0) color = (color & 0x00FFFFFF) | (150u << 24);  // Behind: fainter.
    const ImVec2 tip(centre.x + a.x * r, centre.y + a.y * r);
    draw->AddLine(centre, tip, color, 2.5f);
    draw->AddCircleFilled(tip, 3.5f, color, 12);
    // The label beyond the tip, or beside it when the axis points at the
    // camera or away from it.
    const float len = std::hypot(a.x, a.y);
    const ImVec2 text = ImGui::CalcTextSize(a.label);
    const ImVec2 label = len < 0.2f ? ImVec2(tip.x + 6, tip.y - text.y - 2)
                                    : ImVec2(tip.x + a.x / len * 7 - (a.x < 0 ? text.x : 0),
                                             tip.y + a.y / len * 7 - text.y / 2);
    draw->AddText(label, color, a.label);
  }
}

}  // namespace dactyl::app
