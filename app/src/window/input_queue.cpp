// SPDX-License-Identifier: MIT
#include "dactyl/app/input_queue.h"

#include <algorithm>

namespace dactyl::app {
namespace {

constexpr int kRepeat = 2;
constexpr int kSpace = 32;             // GLFW_KEY_SPACE.
constexpr int kFirstSpecialKey = 256;  // GLFW_KEY_ESCAPE: the keys that type nothing.
constexpr int kCommandMods = 0x0002 | 0x0004 | 0x0008;  // Ctrl, Alt, Super.

// Shift, Ctrl, Alt and Super, left and right (GLFW_KEY_LEFT_SHIFT to
// GLFW_KEY_RIGHT_SUPER).
bool IsModifier(int key) { return key >= 340 && key <= 347; }

bool IsEditingKey(const InputQueue::Event& e) {
  return e.key >= kFirstSpecialKey || (e.mods & kCommandMods) != 0;
}

// A letter, digit or sign typed without Ctrl, Alt or Super. ImGui takes
// its character and never asks whether its key is down, so a whole word
// typed in one slow frame reaches the field in the next, not a letter a
// frame. Space is not one: the release grid plays on it.
bool IsTypingKey(const InputQueue::Event& e) {
  return e.key < kFirstSpecialKey && e.key != kSpace && (e.mods & kCommandMods) == 0;
}

}  // namespace

std::vector<InputQueue::Event> InputQueue::NextFrame() {
  std::vector<Event> out;
  std::vector<int> changed;  // Keys that went down or up this frame.
  std::vector<int> buttons;  // Mouse buttons that did.
  bool text = false, editing = false;
  bool pressed = false;  // A key other than a modifier went down this frame.
  while (!waiting_.empty()) {
    const Event& e = waiting_.front();
    if (e.is_button) {
      if (out.size() != buttons.size() ||  // Keys or text came first.
          std::find(buttons.begin(), buttons.end(), e.key) != buttons.end()) {
        break;
      }
      buttons.push_back(e.key);
    } else if (!buttons.empty()) {
      break;
    } else if (e.is_char) {
      if (editing) break;
      text = true;
    } else if (e.action != kRepeat && IsTypingKey(e)) {
      pressed = pressed || e.action != 0;
    } else if (e.action != kRepeat) {
      if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) break;
      // ImGui reads the modifiers once a frame: Ctrl let go after A went
      // down would take the Ctrl from Ctrl+A.
      if (IsModifier(e.key) && pressed) break;
      pressed = pressed || (!IsModifier(e.key) && e.action != 0);
      if (IsEditingKey(e)) {
        if (text) break;
        editing = true;
      }
      changed.push_back(e.key);
    }
    out.push_back(e);
    waiting_.pop_front();
  }
  return out;
}

}  // namespace dactyl::app
