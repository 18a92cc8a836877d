// SPDX-License-Identifier: MIT
// The release table as a grid: from-letters as rows, to-letters as columns.
// Each cell shows its kind (direct, partial, the whole release), whether
// the collision suggestion agrees, and whether the direct transition
// collides; a click (or a right click, or the arrow keys) selects a cell, a
// double click or Space turns it to the next kind, and the buttons below
// force any kind (undoable, saved like any edit); the viewport plays the
// selected transition in the kind chosen below it, parts that collide in
// red.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "../app/editor_app.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

constexpr ImU32 kSkipped = IM_COL32(112, 186, 170, 255);
constexpr ImU32 kPartial = IM_COL32(150, 178, 232, 255);
constexpr ImU32 kPlayed = IM_COL32(228, 229, 234, 255);
constexpr ImU32 kCollides = IM_COL32(214, 38, 30, 255);
constexpr ImU32 kStuck = IM_COL32(90, 10, 10, 255);
constexpr ImU32 kDisagrees = IM_COL32(245, 146, 18, 255);
constexpr ImU32 kSelected = IM_COL32(30, 96, 230, 255);

ImU32 Faded(ImU32 color, bool shown) { return shown ? color : (color & 0x00FFFFFF) | (60u << 24); }

ImU32 KindColor(TransitionKind kind) {
  switch (kind) {
    case TransitionKind::kDirect:
      return kSkipped;
    case TransitionKind::kPartial:
      return kPartial;
    case TransitionKind::kRelease:
      break;
  }
  return kPlayed;
}

// Sets the cell's kind (one undo step); a partial one gets the table's,
// the suggestion's or a default partial release.
void SetKind(EditorApp& app, int from, int to, TransitionKind kind) {
  const Alphabet& a = app.doc().alphabet();
  const std::string& f = a.letters[from].name;
  const std::string& t = a.letters[to].name;
  const ReleaseTable::Entry before = a.release_table.EntryOf(f, t);
  const ReleaseTable::Entry after{kind, app.review().PartialFor(a, from, to)};
  if (after == before) return;
  app.Execute(SetReleaseEntry(f, t, before, after));
  app.history().Seal();
}

// The next kind: the release, direct, partial, and round again.
void Cycle(EditorApp& app, int from, int to) {
  const Alphabet& a = app.doc().alphabet();
  switch (a.release_table.Kind(a.letters[from].name, a.letters[to].name)) {
    case TransitionKind::kRelease:
      return SetKind(app, from, to, TransitionKind::kDirect);
    case TransitionKind::kDirect:
      return SetKind(app, from, to, TransitionKind::kPartial);
    case TransitionKind::kPartial:
      return SetKind(app, from, to, TransitionKind::kRelease);
  }
}

// Selects a cell; the viewport plays it as the table has it.
void Select(EditorApp& app, int from, int to) {
  EditorState& state = app.state();
  state.SelectReleaseCell(app.doc(), from, to, &app.review());
  state.workspace = Workspace::kRelease;  // The chosen cell is what plays.
}

// One swatch of the legend.
void Legend(ImU32 fill, ImU32 mark, bool dot, const char* text) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float s = ImGui::GetTextLineHeight();
  draw->AddRectFilled(p, ImVec2(p.x + s, p.y + s), fill);
  if (dot) {
    draw->AddCircleFilled(ImVec2(p.x + s / 2, p.y + s / 2), s * 0.22f, mark);
  } else if (mark != 0) {
    draw->AddRect(p, ImVec2(p.x + s, p.y + s), mark, 0, 0, 2);
  }
  ImGui::Dummy(ImVec2(s, s));
  ImGui::SameLine();
  ImGui::TextUnformatted(text);
}

}  // namespace

void DrawReleaseTable(EditorApp& app) {
  EditorState& state = app.state();
  const Document& doc = app.doc();
  const Alphabet& alphabet = doc.alphabet();
  const ReleaseReview& review = app.review();
  // A review made before letters were added, deleted or renamed would
  // put its cells under other letters: the grid waits for the new check.
  const int n = review.MadeFor(alphabet) ? review.size() : 0;
  DrawCollisionProgress(app);
  if (n == 0) {
    if (!app.collisions().checking()) ImGui::TextDisabled("No letters yet.");
    return;
  }
  const ReleaseReview::Counts counts = review.Count(alphabet);
  ImGui::Text("%d pairs: direct %d · partial %d · release %d (%.1f %%)", counts.pairs,
              counts.skipped, counts.partial, counts.Full(), counts.Percent(counts.Full()));
  ImGui::TextDisabled("Suggestion: %d · %d · %d; %d cells disagree", counts.suggested_skips,
                      counts.suggested_partial, counts.SuggestedFull(), counts.disagreements);
  ImGui::TextDisabled("%d transitions collide even through the release", counts.stuck);
  int filter = static_cast<int>(state.release_filter);
  ImGui::RadioButton("All", &filter, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Disagrees", &filter, 1);
  ImGui::SameLine();
  ImGui::RadioButton("Collides", &filter, 2);
  state.release_filter = static_cast<ReleaseFilter>(filter);
  ImGui::SameLine();
  ImGui::BeginDisabled(counts.disagreements == 0);
  if (ImGui::SmallButton("Apply suggestion")) {
    app.Execute(ReplaceReleaseTable(alphabet.release_table, review.SuggestedTable(alphabet),
                                    "Apply the release suggestion"));
    app.history().Seal();
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip(
        "Skip the release wherever the direct transition is free, a partial release where one is "
        "free and quicker, the whole release elsewhere (one undo step)");
  }

  // The grid: row labels on the left, column labels on top.
  const float label = ImGui::CalcTextSize("MM").x + 4;
  const float avail = ImGui::GetContentRegionAvail().x - label;
  const float cell = std::clamp(std::floor(avail / n), 9.f, 22.f);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 top_left = ImGui::GetCursorScreenPos();
  const float line = ImGui::GetTextLineHeight();
  // A column name too wide for its cell even at 2/3 size (SCH) goes on a
  // second header line above, where it may overlap its neighbours' space.
  constexpr float kSmallest = 0.66f;
  bool raised_names = false;
  for (int i = 0; i < n; ++i) {
    raised_names |= ImGui::CalcTextSize(alphabet.letters[i].name.c_str()).x * kSmallest > cell;
  }
  const float header = raised_names ? 2 * line : line;
  const ImVec2 origin(top_left.x + label, top_left.y + header + 2);
  const int from_sel = doc.IndexOf(state.release_from);
  const int to_sel = doc.IndexOf(state.release_to);
  for (int i = 0; i < n; ++i) {
    const char* name = alphabet.letters[i].name.c_str();
    const ImU32 color_row = i == from_sel ? kSelected : IM_COL32(50, 54, 62, 255);
    const ImU32 color_col = i == to_sel ? kSelected : IM_COL32(50, 54, 62, 255);
    // A name wider than its place is drawn smaller (down to 2/3), or raised.
    const ImVec2 size = ImGui::CalcTextSize(name);
    const bool raised = size.x * kSmallest > cell;
    const float col_scale = raised ? 1.f : std::max(kSmallest, std::min(1.f, (cell - 1) / size.x));
    const float row_scale = std::min(1.f, (label - 4) / size.x);
    const float font = ImGui::GetFontSize();
    draw->AddText(ImGui::GetFont(), font * col_scale,
                  ImVec2(origin.x + i * cell + (cell - size.x * col_scale) / 2,
                         top_left.y + (raised ? 0 : header - line * col_scale)),
                  color_col, name);
    draw->AddText(ImGui::GetFont(), font * row_scale,
                  ImVec2(top_left.x, origin.y + i * cell + (cell - line * row_scale) / 2),
                  color_row, name);
  }
  ImGui::SetCursorScreenPos(origin);
  ImGui::InvisibleButton("grid", ImVec2(cell * n, cell * n),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool grid_hovered = ImGui::IsItemHovered();
  // The panel has the keyboard after a click in it (and no text field).
  const bool grid_focused = ImGui::IsWindowFocused() && !ImGui::GetIO().WantTextInput;
  int hover_from = -1, hover_to = -1;
  if (grid_hovered) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    hover_to = std::clamp(static_cast<int>((m.x - origin.x) / cell), 0, n - 1);
    hover_from = std::clamp(static_cast<int>((m.y - origin.y) / cell), 0, n - 1);
    // A click only looks (selects and plays); a double click toggles.
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      Cycle(app, hover_from, hover_to);
      Select(app, hover_from, hover_to);
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) ||
               ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
      Select(app, hover_from, hover_to);
    }
  }
  // Arrow keys move the selection and Space toggles it.
  if (grid_focused && from_sel >= 0 && to_sel >= 0) {
    int f = from_sel, t = to_sel;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) t = std::max(t - 1, 0);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) t = std::min(t + 1, n - 1);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) f = std::max(f - 1, 0);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) f = std::min(f + 1, n - 1);
    if (f != from_sel || t != to_sel) Select(app, f, t);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) {
      Cycle(app, f, t);
      Select(app, f, t);
    }
  }
  // Only the cells in the window's view: a 1,000-letter grid is a million
  // cells, seconds of a frame's time.
  const ImVec2 clip_min = draw->GetClipRectMin(), clip_max = draw->GetClipRectMax();
  auto in_view = [&](float from, float to) {
    return std::make_pair(std::clamp(static_cast<int>(std::floor(from / cell)), 0, n),
                          std::clamp(static_cast<int>(std::ceil(to / cell)), 0, n));
  };
  const auto [first_row, end_row] = in_view(clip_min.y - origin.y, clip_max.y - origin.y);
  const auto [first_col, end_col] = in_view(clip_min.x - origin.x, clip_max.x - origin.x);
  for (int a = first_row; a < end_row; ++a) {
    for (int b = first_col; b < end_col; ++b) {
      const ImVec2 p0(origin.x + b * cell, origin.y + a * cell);
      const ImVec2 p1(p0.x + cell - 1, p0.y + cell - 1);
      const ReleaseSuggestion* s = review.At(a, b);
      if (s == nullptr) {
        draw->AddRect(p0, p1, IM_COL32(200, 200, 205, 255));
        continue;
      }
      const bool shown = review.Shows(alphabet, a, b, state.release_filter);
      const TransitionKind kind =
          alphabet.release_table.Kind(alphabet.letters[a].name, alphabet.letters[b].name);
      draw->AddRectFilled(p0, p1, Faded(KindColor(kind), shown));
      if (s->direct_collides) {
        const ImVec2 c((p0.x + p1.x) / 2, (p0.y + p1.y) / 2);
        draw->AddCircleFilled(c, cell * 0.2f, Faded(kCollides, shown));
        if (s->release_collides) draw->AddCircle(c, cell * 0.3f, Faded(kStuck, shown), 0, 1.5f);
      }
      if (kind != s->kind()) draw->AddRect(p0, p1, Faded(kDisagrees, shown), 0, 0, 2);
    }
  }
  if (from_sel >= 0 && to_sel >= 0 && from_sel < n && to_sel < n) {
    const ImVec2 p0(origin.x + to_sel * cell - 1, origin.y + from_sel * cell - 1);
    draw->AddRect(p0, ImVec2(p0.x + cell + 1, p0.y + cell + 1), kSelected, 0, 0, 2.5f);
  }
  if (hover_from >= 0) {
    const ImVec2 p0(origin.x + hover_to * cell, origin.y + hover_from * cell);
    draw->AddRect(p0, ImVec2(p0.x + cell - 1, p0.y + cell - 1), IM_COL32(20, 20, 24, 255));
    ImGui::SetTooltip("%s\n(click: play · double click or Space: next kind)",
                      review.Describe(alphabet, hover_from, hover_to).c_str());
  }

  ImGui::Spacing();
  Legend(kSkipped, 0, false, "skipped  ");
  ImGui::SameLine();
  Legend(kPartial, 0, false, "partial  ");
  ImGui::SameLine();
  Legend(kPlayed, 0, false, "release played");
  Legend(kPlayed, kDisagrees, false, "disagrees with the suggestion");
  Legend(kPlayed, kCollides, true, "direct path collides (ringed: even via the release)");

  ImGui::Separator();
  if (from_sel < 0 || to_sel < 0) {
    ImGui::TextDisabled("Click a cell to play its transition in the viewport.");
    return;
  }
  ImGui::Text("%s → %s", alphabet.letters[from_sel].name.c_str(),
              alphabet.letters[to_sel].name.c_str());
  ImGui::SameLine();
  // The table's entry, forced to any kind.
  const TransitionKind table_kind =
      alphabet.release_table.Kind(alphabet.letters[from_sel].name, alphabet.letters[to_sel].name);
  ImGui::TextUnformatted("Table:");
  const struct {
    TransitionKind kind;
    const char* label;
  } kinds[] = {{TransitionKind::kDirect, "direct"},
               {TransitionKind::kPartial, "partial"},
               {TransitionKind::kRelease, "release"}};
  for (const auto& k : kinds) {
    ImGui::SameLine();
    ImGui::PushID(k.label);
    if (ImGui::RadioButton(k.label, table_kind == k.kind) && table_kind != k.kind) {
      SetKind(app, from_sel, to_sel, k.kind);
      Select(app, from_sel, to_sel);
    }
    ImGui::PopID();
  }
  // Which of the three the viewport plays.
  ImGui::TextUnformatted("Play:");
  for (const auto& k : kinds) {
    ImGui::SameLine();
    ImGui::PushID(k.label);
    ImGui::PushID("play");
    if (ImGui::RadioButton(k.label, state.preview_kind == k.kind)) {
      state.preview_kind = k.kind;
      state.preview_partial = app.review().PartialFor(alphabet, from_sel, to_sel);
      state.transition_playing = true;
    }
    ImGui::PopID();
    ImGui::PopID();
  }
  if (ImGui::Button(state.transition_playing ? "Pause" : "Play")) {
    state.transition_playing = !state.transition_playing;
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderFloat("##transition time", &state.transition_time, 0,
                     std::max(app.transition_span(), 0.01f), "%.2f s");
  if (ImGui::IsItemActive()) state.transition_playing = false;
  ImGui::TextWrapped("%s", review.Describe(alphabet, from_sel, to_sel).c_str());
}

}  // namespace dactyl::editor
