// SPDX-License-Identifier: MIT
// The selected letter's reference image, under its phases in the Gesture
// panel: the image's path (Load, Clear), behind or beside the hand, and
// its opacity, scale and offset; each change one undo step, a slider's
// drag one step too.
#include <optional>
#include <string>

#include "../app/editor_app.h"
#include "panels.h"

namespace dactyl::editor {
namespace {

// A slider over one number of the reference; true while it changes it.
bool ReferenceSlider(EditorApp& app, const ReferenceImage& shown, const char* label,
                     float ReferenceImage::*member, float lo, float hi, const char* format,
                     ImGuiSliderFlags flags = 0) {
  float value = shown.*member;
  // Ctrl+click types a value: kept inside the range, so the file reads back.
  const bool changed =
      ImGui::SliderFloat(label, &value, lo, hi, format, flags | ImGuiSliderFlags_AlwaysClamp);
  if (changed) {
    ReferenceImage after = shown;
    after.*member = value;
    app.SetReference(after, std::string("Reference ") + label);
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) app.history().Seal();
  return changed;
}

}  // namespace

void DrawReferenceImageSection(EditorApp& app) {
  const LetterId id = app.state().letter;
  const ReferenceImage* reference = app.doc().Reference(id);
  PanelText& text = app.panel_text();
  const std::string image = reference != nullptr ? reference->image : "";
  // The field follows the document (another letter, an undo) unless the
  // author is typing into it.
  const auto follow = [&] {
    text.reference_letter = id;
    text.reference_shown = image;
    text.reference_path = image;
  };
  if (text.reference_letter != id) {
    follow();
    text.reference_error.clear();
  }
  ImGui::Separator();
  if (!ImGui::CollapsingHeader("Reference image", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushID("reference");
  ImGui::SetNextItemWidth(-1);
  const bool entered = InputString("##path", "PNG or JPEG file", &text.reference_path,
                                   ImGuiInputTextFlags_EnterReturnsTrue);
  if (!ImGui::IsItemActive() && text.reference_shown != image) follow();
  const bool load = ImGui::Button("Load");  // Drawn on Enter's frame too.
  if (entered || load) app.LoadReferenceImage(text.reference_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(reference == nullptr);
  if (ImGui::Button("Clear")) {
    app.SetReference(std::nullopt, "Clear reference image");
    app.history().Seal();
    text.reference_error.clear();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  // The chosen photo goes into the field and is loaded at once.
  PanelText* fields = &text;
  app.BrowseButton(
      "browse reference",
      app::FilesRequest(app::ChooserKind::kOpenFile, "Reference image", "PNG and JPEG images",
                        {"*.png", "*.jpg", "*.jpeg", "*.PNG", "*.JPG", "*.JPEG"}),
      kReferenceFolders, &text.reference_path,
      [&app, fields] { app.LoadReferenceImage(fields->reference_path); });
  if (!text.reference_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.1f, 0.1f, 1));
    ImGui::TextWrapped("%s", text.reference_error.c_str());
    ImGui::PopStyleColor();
  }
  const ReferenceImage shown = reference != nullptr ? *reference : ReferenceImage{};
  ImGui::BeginDisabled(reference == nullptr);
  int placement = shown.placement == ReferencePlacement::kBeside ? 1 : 0;
  const int before = placement;
  ImGui::RadioButton("Behind", &placement, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Beside", &placement, 1);
  if (placement != before) {
    ReferenceImage after = shown;
    after.placement = placement == 1 ? ReferencePlacement::kBeside : ReferencePlacement::kBehind;
    app.SetReference(after, placement == 1 ? "Reference beside" : "Reference behind");
    app.history().Seal();
  }
  ImGui::PushItemWidth(-70);
  ReferenceSlider(app, shown, "Opacity", &ReferenceImage::opacity, 0, 1, "%.2f");
  ReferenceSlider(app, shown, "Scale", &ReferenceImage::scale, kMinReferenceScale,
                  kMaxReferenceScale, "%.2f x", ImGuiSliderFlags_Logarithmic);
  ReferenceSlider(app, shown, "Offset X", &ReferenceImage::offset_x, -kMaxReferenceOffset,
                  kMaxReferenceOffset, "%.2f");
  ReferenceSlider(app, shown, "Offset Y", &ReferenceImage::offset_y, -kMaxReferenceOffset,
                  kMaxReferenceOffset, "%.2f");
  ImGui::PopItemWidth();
  ImGui::EndDisabled();
  ImGui::PopID();
}

}  // namespace dactyl::editor
