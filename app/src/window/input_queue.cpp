// SPDX-License-Identifier: MIT
#include "dactyl/app/input_queue.h"

#include <algorithm>

namespace dactyl::app {
namespace {

constexpr int kRepeat = 2;
constexpr int kFirstSpecialKey = 256;  // GLFW_KEY_ESCAPE: the keys that type nothing.
constexpr int kCommandMods = 0x0002 | 0x0004 | 0x0008;  // Ctrl, Alt, Super.

bool IsEditingKey(const InputQueue::Event& e) {
  return e.key >= kFirstSpecialKey || (e.mods & kCommandMods) != 0;
}

}  // namespace

std::vector<InputQueue::Event> InputQueue::NextFrame() {
  std::vector<Event> out;
  std::vector<int> changed;  // Keys that went down or up this frame.
  std::vector<int> buttons;  // Mouse buttons that did.
  bool text = false, editing = false;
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
    } else if (e.action != kRepeat) {
      if (std::find(changed.begin(), changed.end(), e.key) != changed.end()) break;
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
