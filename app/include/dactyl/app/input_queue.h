// SPDX-License-Identifier: MIT
// Keys and characters handed to Dear ImGui at most one change a key a
// frame, in the order they came.
//
// Dear ImGui 1.86 sees each key as down or up once a frame and takes a
// frame's characters before its keys. On a slow frame (a big alphabet, a
// slow machine, a sanitizer build) a key pressed and released between two
// frames is never seen (Enter, Backspace, Ctrl+A lost), and Ctrl+A then
// typed text, or text then Backspace, are applied in the wrong order. The
// queue sits between the window's events and ImGui's callbacks and hands
// out, each frame, events up to the first one that would conflict with
// those already handed out that frame (as Dear ImGui 1.87's input queue
// does): a second change of the same key, an editing key (not a printable
// one: Enter, arrows, modifiers, anything with Ctrl, Alt or Super) after
// text, text after an editing key, or a modifier's change after another
// key went down (ImGui takes the modifiers as they are at the frame's end: X can
// send Ctrl's release before A's, and Ctrl let go in the frame A went down
// in made Ctrl+A a plain A). The rest waits for the next frames. A key that
// only types (a letter, digit or sign without Ctrl, Alt or Super; not
// Space) never conflicts: ImGui takes its character, not its state, so a
// word typed during a slow frame arrives whole in the next one.
// Mouse buttons wait their turn too (a click never overtakes the text
// typed before it, and a click shorter than a frame is down for one frame
// and up the next): a button change never shares a frame with keys or
// text, nor with another change of the same button.
#ifndef DACTYL_APP_INPUT_QUEUE_H_
#define DACTYL_APP_INPUT_QUEUE_H_

#include <cstddef>
#include <deque>
#include <vector>

namespace dactyl::app {

class InputQueue {
 public:
  struct Event {
    bool is_char;
    int key, scancode, action, mods;  // GLFW's (action 0 up, 1 down, 2 repeat).
    unsigned codepoint;               // When is_char.
    bool is_button = false;           // A mouse button: `key` is its number,
    double x = 0, y = 0;              // and this where the pointer was.
  };
  static Event Key(int key, int scancode, int action, int mods) {
    return {false, key, scancode, action, mods, 0};
  }
  static Event Char(unsigned codepoint) { return {true, 0, 0, 0, 0, codepoint}; }
  static Event Button(int button, int action, int mods, double x, double y) {
    return {false, button, 0, action, mods, 0, true, x, y};
  }

  void Push(const Event& e) { waiting_.push_back(e); }
  // This frame's events, in order; the rest stay queued.
  std::vector<Event> NextFrame();
  size_t waiting() const { return waiting_.size(); }

 private:
  std::deque<Event> waiting_;
};

}  // namespace dactyl::app

#endif  // DACTYL_APP_INPUT_QUEUE_H_
