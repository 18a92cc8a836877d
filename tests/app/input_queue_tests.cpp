// SPDX-License-Identifier: MIT
#include "dactyl/app/input_queue.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dactyl::app {
namespace {

using Event = InputQueue::Event;
constexpr int kUp = 0, kDown = 1, kRepeat = 2;
constexpr int kCtrlMod = 0x0002, kShiftMod = 0x0001;
constexpr int kEnter = 257, kBackspace = 259, kCtrl = 341, kShift = 340, kA = 65, kB = 66;

// Presses and releases `key` with `mods`, as a tap faster than a frame.
void Tap(InputQueue* q, int key, int mods = 0) {
  q->Push(InputQueue::Key(key, 0, kDown, mods));
  q->Push(InputQueue::Key(key, 0, kUp, mods));
}
// Ctrl+A faster than a frame: Ctrl down, A tapped with Ctrl, Ctrl up.
void TapCtrlA(InputQueue* q) {
  q->Push(InputQueue::Key(kCtrl, 0, kDown, 0));
  Tap(q, kA, kCtrlMod);
  q->Push(InputQueue::Key(kCtrl, 0, kUp, kCtrlMod));
}
void Type(InputQueue* q, const std::string& text) {
  for (char c : text) {
    const int key = c >= 'a' && c <= 'z' ? c - 'a' + kA : c;
    q->Push(InputQueue::Key(key, 0, kDown, 0));
    q->Push(InputQueue::Char(static_cast<unsigned>(c)));
    q->Push(InputQueue::Key(key, 0, kUp, 0));
  }
}

// What a frame hands out, written as "v" / "^" / "r" + key for down, up and
// repeat, "'c" for a character.
std::string Frame(InputQueue* q) {
  std::string s;
  for (const Event& e : q->NextFrame()) {
    if (!s.empty()) s += ' ';
    if (e.is_button) {
      s += e.action == kDown ? "click" : "release";
      s += std::to_string(e.key);
    } else if (e.is_char) {
      s += '\'';
      s += static_cast<char>(e.codepoint);
    } else {
      s += e.action == kDown ? "v" : e.action == kUp ? "^" : "r";
      s += std::to_string(e.key);
    }
  }
  return s;
}

TEST(InputQueue, ATapFasterThanAFrameIsDownForOneFrameAndUpTheNext) {
  InputQueue q;
  Tap(&q, kEnter);
  EXPECT_EQ(Frame(&q), "v257");
  EXPECT_EQ(Frame(&q), "^257");
  EXPECT_EQ(Frame(&q), "");
}

TEST(InputQueue, KeysHeldOverFramesPassAtOnce) {
  InputQueue q;
  q.Push(InputQueue::Key(kEnter, 0, kDown, 0));
  EXPECT_EQ(Frame(&q), "v257");
  q.Push(InputQueue::Key(kEnter, 0, kRepeat, 0));
  q.Push(InputQueue::Key(kEnter, 0, kRepeat, 0));
  q.Push(InputQueue::Key(kEnter, 0, kUp, 0));
  EXPECT_EQ(Frame(&q), "r257 r257 ^257");
}

TEST(InputQueue, AChordTappedInOneFrameIsDownTogether) {
  InputQueue q;
  TapCtrlA(&q);
  EXPECT_EQ(Frame(&q), "v341 v65");
  EXPECT_EQ(Frame(&q), "^65 ^341");
}

TEST(InputQueue, CtrlLetGoBeforeTheLetterStaysDownWhileTheLetterGoesDown) {
  // xdotool's ctrl+a as X gave it in a slow frame: Ctrl down in one frame,
  // then A down, Ctrl up and A up in the next. ImGui reads the modifiers
  // at the frame's end: A and Ctrl's release in one frame was a plain A
  // (the typed path went into the middle of the old one).
  InputQueue q;
  q.Push(InputQueue::Key(kCtrl, 0, kDown, 0));
  EXPECT_EQ(Frame(&q), "v341");
  q.Push(InputQueue::Key(kA, 0, kDown, kCtrlMod));
  q.Push(InputQueue::Key(kCtrl, 0, kUp, kCtrlMod));
  q.Push(InputQueue::Key(kA, 0, kUp, 0));
  EXPECT_EQ(Frame(&q), "v65");
  EXPECT_EQ(Frame(&q), "^341 ^65");
  // A modifier's change before the key is no conflict: Shift then A.
  q.Push(InputQueue::Key(kShift, 0, kDown, 0));
  q.Push(InputQueue::Key(kB, 0, kDown, kShiftMod));
  EXPECT_EQ(Frame(&q), "v340 v66");
}

TEST(InputQueue, TextTypedAfterSelectAllWaitsForTheSelection) {
  // Ctrl+A, then "ab": ImGui takes a frame's text before its keys, so the
  // text must come a frame later or the selection swallows it.
  InputQueue q;
  TapCtrlA(&q);
  Type(&q, "ab");
  EXPECT_EQ(Frame(&q), "v341 v65");
  // A's key comes with Ctrl's release (ImGui only types its character).
  EXPECT_EQ(Frame(&q), "^65 ^341 v65");
  EXPECT_EQ(Frame(&q), "'a ^65 v66 'b ^66");
  EXPECT_EQ(q.waiting(), 0u);
}

TEST(InputQueue, BackspaceAfterTextWaitsForTheText) {
  InputQueue q;
  Type(&q, "ab");
  Tap(&q, kBackspace);
  Type(&q, "b");
  EXPECT_EQ(Frame(&q), "v65 'a ^65 v66 'b ^66");
  EXPECT_EQ(Frame(&q), "v259");  // Not with the text: ImGui would erase first.
  EXPECT_EQ(Frame(&q), "^259 v66");
  EXPECT_EQ(Frame(&q), "'b ^66");
}

TEST(InputQueue, AWordTypedInOneFrameArrivesWhole) {
  // Letters, digits and signs only type: ImGui takes their characters, so
  // "aab" typed during a slow frame comes in the next, the same letter
  // twice too (it came a letter a frame: 4 letters a second at 250 ms).
  InputQueue q;
  Type(&q, "aab");
  EXPECT_EQ(Frame(&q), "v65 'a ^65 v65 'a ^65 v66 'b ^66");
  EXPECT_EQ(q.waiting(), 0u);
}

TEST(InputQueue, SpaceStillGoesDownForAFrame) {
  // The release grid plays on Space, which it asks ImGui about.
  InputQueue q;
  Type(&q, "a");
  Tap(&q, ' ');
  Tap(&q, ' ');
  EXPECT_EQ(Frame(&q), "v65 'a ^65 v32");
  EXPECT_EQ(Frame(&q), "^32");
  EXPECT_EQ(Frame(&q), "v32");
  EXPECT_EQ(Frame(&q), "^32");
}

TEST(InputQueue, ShiftIsDownBeforeTheLetterItChanges) {
  InputQueue q;
  q.Push(InputQueue::Key(kShift, 0, kDown, 0));
  q.Push(InputQueue::Key(kA, 0, kDown, kShiftMod));
  q.Push(InputQueue::Char('A'));
  q.Push(InputQueue::Key(kA, 0, kUp, kShiftMod));
  q.Push(InputQueue::Key(kShift, 0, kUp, kShiftMod));
  EXPECT_EQ(Frame(&q), "v340 v65");
  EXPECT_EQ(Frame(&q), "'A ^65");
  EXPECT_EQ(Frame(&q), "^340");
}

// A click of button `b` faster than a frame, at (10, 20).
void Click(InputQueue* q, int b = 0) {
  q->Push(InputQueue::Button(b, kDown, 0, 10, 20));
  q->Push(InputQueue::Button(b, kUp, 0, 10, 20));
}

TEST(InputQueue, AClickWaitsForTheTextTypedBeforeIt) {
  // "newalpha" then a click on Create: the click came first ("newalph").
  InputQueue q;
  Type(&q, "aa");
  Click(&q);
  Type(&q, "b");
  EXPECT_EQ(Frame(&q), "v65 'a ^65 v65 'a ^65");
  EXPECT_EQ(Frame(&q), "click0");
  EXPECT_EQ(Frame(&q), "release0");    // A click shorter than a frame: down, then up.
  EXPECT_EQ(Frame(&q), "v66 'b ^66");  // Text after the click goes where it clicked.
}

TEST(InputQueue, TwoButtonsMayChangeTogetherButNotOneTwice) {
  InputQueue q;
  q.Push(InputQueue::Button(0, kDown, 0, 1, 2));
  q.Push(InputQueue::Button(1, kDown, 0, 1, 2));
  q.Push(InputQueue::Button(0, kUp, 0, 3, 4));
  const std::vector<Event> first = q.NextFrame();
  ASSERT_EQ(first.size(), 2u);
  const std::vector<Event> second = q.NextFrame();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].x, 3);
  EXPECT_EQ(second[0].y, 4);
}

TEST(InputQueue, ACtrlClickHasCtrlDownFirst) {
  InputQueue q;
  q.Push(InputQueue::Key(kCtrl, 0, kDown, 0));
  Click(&q);
  q.Push(InputQueue::Key(kCtrl, 0, kUp, kCtrlMod));
  EXPECT_EQ(Frame(&q), "v341");
  EXPECT_EQ(Frame(&q), "click0");
  EXPECT_EQ(Frame(&q), "release0");
  EXPECT_EQ(Frame(&q), "^341");
}

}  // namespace
}  // namespace dactyl::app
