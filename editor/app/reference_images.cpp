// SPDX-License-Identifier: MIT
// The selected letter's reference image: setting it from a typed path,
// its problems in the Problems list, and drawing it in the viewport
// behind or beside the hand (editor_app.h).
#include <imgui.h>

#include <cstdio>

#include "dactyl/editor/problem_list.h"
#include "dactyl/io/platform.h"
#include "dactyl/io/reference_images_io.h"
#include "editor_app.h"

namespace dactyl::editor {
namespace {

bool Exists(const std::string& path) { return StatPath(path).exists; }

}  // namespace

bool EditorApp::LoadReferenceImage(const std::string& typed) {
  PanelText& text = panel_text_;
  std::string path = typed;
  while (!path.empty() && (path.back() == ' ' || path.back() == '\n')) path.pop_back();
  while (!path.empty() && path.front() == ' ') path.erase(0, 1);
  const Letter* letter = doc().FindLetter(state_.letter);
  std::string why;
  if (letter == nullptr) {
    why = "no letter selected";
  } else if (path.empty()) {
    why = "type the path of a PNG or JPEG image";
  } else {
    // A relative path names a file of the alphabet folder when there is
    // one, else one of the current folder.
    if (path[0] != '/' && Exists(ReferenceImagePath(doc().dir(), path))) {
      path = ReferenceImagePath(doc().dir(), path);
    }
    why = ReferenceImageFileProblem("", path);
    if (why.empty() && reference_images_.Get(path) == nullptr) {
      why = "'" + path + "' cannot be shown";
      for (const Problem& p : reference_images_.problems()) {
        if (p.path == path) why = p.message;
      }
    }
  }
  if (!why.empty()) {
    text.reference_error = why;
    status_ = "Reference image not set: " + why;
    std::printf("%s\n", status_.c_str());
    std::fflush(stdout);
    return false;
  }
  const ReferenceImage* before = doc().Reference(state_.letter);
  ReferenceImage after = before != nullptr ? *before : ReferenceImage{};
  after.image = ReferenceImageRelativePath(doc().dir(), path);
  SetReference(after, "Reference image of " + letter->name);
  history().Seal();
  text.reference_error.clear();
  status_ = "Reference image of " + letter->name + ": " + after.image;
  std::printf("%s\n", status_.c_str());
  std::fflush(stdout);
  return true;
}

void EditorApp::SetReference(std::optional<ReferenceImage> after, const std::string& label) {
  const ReferenceImage* before = doc().Reference(state_.letter);
  if (doc().FindLetter(state_.letter) == nullptr) return;
  if (after) after->Clamp();
  if ((before == nullptr && !after) || (before != nullptr && after && *before == *after)) return;
  Execute(editor::SetReference(state_.letter,
                               before ? std::optional<ReferenceImage>(*before) : std::nullopt,
                               std::move(after), label));
}

const ReferenceImage* EditorApp::ShownReference() const {
  return preview_.Shown(state_) == Workspace::kLetter ? doc().Reference(state_.letter) : nullptr;
}

app::ReferenceLayout EditorApp::ShownReferenceLayout() const {
  const ReferenceImage* reference = ShownReference();
  if (reference == nullptr) return {viewport_, viewport_, {}};
  // The image's size, once it is decoded (the hand's place does not wait
  // for it).
  const std::string path = ReferenceImagePath(doc().dir(), reference->image);
  int w = 0, h = 0;
  if (const gl::ImageQuad* quad = reference_images_.Find(path)) {
    w = quad->width();
    h = quad->height();
  }
  return app::LayOutReference(viewport_, *reference, w, h);
}

void EditorApp::DrawReferenceImage(const ReferenceImage& reference, int fb_height) {
  if (!ReferenceImageFileProblem(doc().dir(), reference.image).empty()) return;
  const gl::ImageQuad* quad =
      reference_images_.Get(ReferenceImagePath(doc().dir(), reference.image));
  if (quad == nullptr) return;
  const app::ReferenceLayout fitted =
      app::LayOutReference(viewport_, reference, quad->width(), quad->height());
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const app::PixelRect& i = fitted.image;
  const app::PixelRect& a = fitted.area;
  const int clip_y = fb_height - int((a.y + a.h) * scale.y);
  quad->Draw(int(i.x * scale.x), fb_height - int((i.y + i.h) * scale.y), int(i.w * scale.x),
             int(i.h * scale.y), int(a.x * scale.x), clip_y, int(a.w * scale.x), int(a.h * scale.y),
             reference.opacity);
}

Problems EditorApp::ReferenceProblems() const {
  Problems problems = ReferenceImageProblems(doc());
  for (const LetterReference& r : doc().References()) {
    const std::string path = ReferenceImagePath(doc().dir(), r.reference.image);
    // As the file checks say it: which letter, which image, what is wrong.
    for (const Problem& p : reference_images_.problems()) {
      if (p.path != path) continue;
      problems.AddError(
          JoinPath(doc().dir(), kReferencesFileName), 0,
          "letter '" + r.letter + "': image '" + r.reference.image + "' " + p.message);
    }
  }
  return problems;
}

bool EditorApp::ReferencedImagesChanged() {
  std::string images;
  for (const LetterReference& r : doc().References()) {
    images += r.letter + '\n' + r.reference.image + '\n';
  }
  if (images == referenced_images_ && reference_images_.generation() == reference_generation_) {
    return false;
  }
  referenced_images_ = images;
  reference_generation_ = reference_images_.generation();
  return true;
}

}  // namespace dactyl::editor
