// SPDX-License-Identifier: MIT
#include "dactyl/app/text_strip.h"

#include <imgui.h>

#include <algorithm>

#include "dactyl/app/text_strip_layout.h"

namespace dactyl::app {
namespace {

ImU32 ToImGui(uint32_t rgba) {
  return IM_COL32(rgba >> 24, (rgba >> 16) & 0xff, (rgba >> 8) & 0xff, rgba & 0xff);
}

}  // namespace

TextStripPointer DrawTextStrip(const std::string& text, const SpellResult& spelled, int current,
                               float width) {
  const StripLayout layout =
      LayOutStrip(text, spelled, current, width,
                  [](const char* b, const char* e) { return ImGui::CalcTextSize(b, e).x; });
  const std::vector<StripPiece>& pieces = layout.pieces;
  const std::vector<float>& x = layout.x;
  const float scroll = layout.scroll;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float height = ImGui::GetTextLineHeight();
  const float pad = 4;
  draw->PushClipRect(origin, ImVec2(origin.x + width, origin.y + height + 2 * pad), true);
  for (size_t i = 0; i < pieces.size(); ++i) {
    const StripPiece& p = pieces[i];
    const ImVec2 at(origin.x + x[i] - scroll, origin.y + pad);
    const char* b = text.data() + p.begin;
    const char* e = text.data() + p.end;
    const ImU32 color = ToImGui(StripPieceColor(p, current));
    if (p.kind == StripPieceKind::kLetter && p.letter == current) {
      draw->AddRectFilled(ImVec2(at.x - 3, at.y - 2),
                          ImVec2(origin.x + x[i + 1] - scroll + 2, at.y + height + 2),
                          ToImGui(kStripCurrentBox), 4);
    }
    draw->AddText(at, color, b, e);
    if (p.kind == StripPieceKind::kSkipped) {
      const float mid = at.y + height * 0.55f;
      draw->AddLine(ImVec2(at.x, mid), ImVec2(origin.x + x[i + 1] - scroll, mid), color, 1.5f);
    }
  }
  draw->PopClipRect();
  ImGui::InvisibleButton("text strip", ImVec2(std::max(width, 1.f), height + 2 * pad));
  TextStripPointer pointer;
  if (ImGui::IsItemHovered()) {
    const float mouse = ImGui::GetIO().MousePos.x - origin.x + scroll;
    for (size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].kind == StripPieceKind::kLetter && mouse >= x[i] && mouse < x[i + 1]) {
        pointer.hovered = pieces[i].letter;
      }
    }
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) pointer.clicked = pointer.hovered;
  }
  return pointer;
}

}  // namespace dactyl::app
