// SPDX-License-Identifier: MIT
#include "dactyl/app/text_strip.h"

#include <imgui.h>

#include <algorithm>
#include <vector>

namespace dactyl::app {
namespace {

enum class PieceKind { kLetter, kSkipped, kOther };

struct Piece {
  size_t begin = 0, end = 0;
  PieceKind kind = PieceKind::kOther;
  int letter = -1;
};

// Splits the text into letters, skipped characters and the rest (spaces,
// punctuation), in order.
std::vector<Piece> Pieces(const std::string& text, const SpellResult& spelled) {
  std::vector<Piece> marked;
  const auto& letters = spelled.timeline.letters;
  for (int i = 0; i < static_cast<int>(letters.size()); ++i) {
    marked.push_back({letters[i].text_offset, letters[i].text_offset + letters[i].text_length,
                      PieceKind::kLetter, i});
  }
  for (const SkippedText& s : spelled.skipped) {
    marked.push_back({s.offset, s.offset + s.length, PieceKind::kSkipped, -1});
  }
  std::sort(marked.begin(), marked.end(),
            [](const Piece& a, const Piece& b) { return a.begin < b.begin; });
  std::vector<Piece> pieces;
  size_t at = 0;
  for (const Piece& p : marked) {
    if (p.begin > at) pieces.push_back({at, p.begin, PieceKind::kOther, -1});
    pieces.push_back(p);
    at = p.end;
  }
  if (at < text.size()) pieces.push_back({at, text.size(), PieceKind::kOther, -1});
  return pieces;
}

}  // namespace

TextStripPointer DrawTextStrip(const std::string& text, const SpellResult& spelled, int current,
                               float width) {
  const std::vector<Piece> pieces = Pieces(text, spelled);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float height = ImGui::GetTextLineHeight();
  const float pad = 4;

  // Widths first, to scroll the current letter into the middle.
  std::vector<float> x(pieces.size() + 1, 0);
  float current_x = 0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const char* b = text.data() + pieces[i].begin;
    const char* e = text.data() + pieces[i].end;
    x[i + 1] = x[i] + ImGui::CalcTextSize(b, e).x + (pieces[i].kind == PieceKind::kLetter ? 1 : 0);
    if (pieces[i].letter == current) current_x = (x[i] + x[i + 1]) / 2;
  }
  float scroll = 0;
  if (x.back() > width) {
    scroll = std::clamp(current_x - width / 2, 0.f, x.back() - width);
  }
  draw->PushClipRect(origin, ImVec2(origin.x + width, origin.y + height + 2 * pad), true);
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Piece& p = pieces[i];
    const ImVec2 at(origin.x + x[i] - scroll, origin.y + pad);
    const char* b = text.data() + p.begin;
    const char* e = text.data() + p.end;
    ImU32 color = IM_COL32(40, 44, 52, 255);
    if (p.kind == PieceKind::kSkipped) {
      color = IM_COL32(150, 150, 155, 255);
    } else if (p.kind == PieceKind::kLetter && current >= 0 && p.letter < current) {
      color = IM_COL32(110, 116, 128, 255);
    }
    if (p.kind == PieceKind::kLetter && p.letter == current) {
      draw->AddRectFilled(ImVec2(at.x - 3, at.y - 2),
                          ImVec2(origin.x + x[i + 1] - scroll + 2, at.y + height + 2),
                          IM_COL32(255, 196, 60, 255), 4);
      color = IM_COL32(20, 20, 24, 255);
    }
    draw->AddText(at, color, b, e);
    if (p.kind == PieceKind::kSkipped) {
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
      if (pieces[i].kind == PieceKind::kLetter && mouse >= x[i] && mouse < x[i + 1]) {
        pointer.hovered = pieces[i].letter;
      }
    }
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) pointer.clicked = pointer.hovered;
  }
  return pointer;
}

}  // namespace dactyl::app
