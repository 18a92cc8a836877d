// SPDX-License-Identifier: MIT
// A text field over a std::string of any length (Dear ImGui's resize
// callback), instead of a fixed char buffer that cuts what it cannot hold.
#include <string>

#include "panels.h"

namespace dactyl::editor {
namespace {

int Resize(ImGuiInputTextCallbackData* data) {
  if (data->EventFlag == ImGuiInputTextFlags_CallbackResize) {
    auto* text = static_cast<std::string*>(data->UserData);
    text->resize(static_cast<size_t>(data->BufTextLen));
    data->Buf = text->data();
  }
  return 0;
}

}  // namespace

bool InputString(const char* id, const char* hint, std::string* text, ImGuiInputTextFlags flags) {
  return ImGui::InputTextWithHint(id, hint, text->data(), text->capacity() + 1,
                                  flags | ImGuiInputTextFlags_CallbackResize, Resize, text);
}

}  // namespace dactyl::editor
