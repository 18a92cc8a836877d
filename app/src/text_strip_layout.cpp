// SPDX-License-Identifier: MIT
#include "dactyl/app/text_strip_layout.h"

#include <algorithm>

namespace dactyl::app {

std::vector<StripPiece> StripPieces(const std::string& text, const SpellResult& spelled) {
  std::vector<StripPiece> marked;
  const auto& letters = spelled.timeline.letters;
  for (int i = 0; i < static_cast<int>(letters.size()); ++i) {
    marked.push_back({letters[i].text_offset, letters[i].text_offset + letters[i].text_length,
                      StripPieceKind::kLetter, i});
  }
  for (const SkippedText& s : spelled.skipped) {
    marked.push_back({s.offset, s.offset + s.length, StripPieceKind::kSkipped, -1});
  }
  std::sort(marked.begin(), marked.end(),
            [](const StripPiece& a, const StripPiece& b) { return a.begin < b.begin; });
  std::vector<StripPiece> pieces;
  size_t at = 0;
  for (const StripPiece& p : marked) {
    if (p.begin > at) pieces.push_back({at, p.begin, StripPieceKind::kOther, -1});
    pieces.push_back(p);
    at = p.end;
  }
  if (at < text.size()) pieces.push_back({at, text.size(), StripPieceKind::kOther, -1});
  return pieces;
}

StripLayout LayOutStrip(const std::string& text, const SpellResult& spelled, int current,
                        float width, const MeasureText& measure) {
  StripLayout layout;
  layout.pieces = StripPieces(text, spelled);
  const std::vector<StripPiece>& pieces = layout.pieces;
  layout.x.assign(pieces.size() + 1, 0);
  float current_x = 0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const char* b = text.data() + pieces[i].begin;
    const char* e = text.data() + pieces[i].end;
    layout.x[i + 1] =
        layout.x[i] + measure(b, e) + (pieces[i].kind == StripPieceKind::kLetter ? 1 : 0);
    if (pieces[i].letter == current) current_x = (layout.x[i] + layout.x[i + 1]) / 2;
  }
  if (layout.x.back() > width) {
    layout.scroll = std::clamp(current_x - width / 2, 0.f, layout.x.back() - width);
  }
  return layout;
}

uint32_t StripPieceColor(const StripPiece& piece, int current) {
  if (piece.kind == StripPieceKind::kSkipped) return kStripSkipped;
  if (piece.kind != StripPieceKind::kLetter || current < 0) return kStripText;
  if (piece.letter == current) return kStripCurrentText;
  return piece.letter < current ? kStripSpelled : kStripText;
}

}  // namespace dactyl::app
