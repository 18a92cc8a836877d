#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Left-handed signing switched at run time, through real input (xdotool
# under Xvfb): F8 in the player turns the right hand into the mirrored left
# one (the last frame equals a run started with --left, and differs from a
# run without the key); Ctrl+L in the editor does the same for the viewport,
# and the word export that follows writes a left hand.
# Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" left_hand_test.sh PLAYER EDITOR FIXTURE DTD
player="$1"
shift
source "$(dirname "$0")/editor_common.sh"

# play NAME [key KEY] [OPTIONS...]: FRAMES (300) fixed 1/60 s frames of
# HELLO, the last one saved as NAME.png; with "key KEY" first, KEY is
# pressed on the player's first frames (its frame beacon says when: the
# frames are fixed, so the last one shows the same pose whenever the key
# came, as long as it came before it).
play() {
  local name="$1" key=""
  shift
  [[ "${1:-}" == key ]] && { key="$2"; shift 2; }
  rm -f "$DACTYL_FRAME_FILE"
  "$player" --size 480x320 --samples 0 --frames "${FRAMES:-300}" --screenshot "$work/$name.png" "$@" HELLO &
  local p=$!
  if [[ -n "$key" ]]; then
    # The pointer over the window (no window manager: the keyboard goes
    # where the pointer is) once it is up, then the key.
    for _ in $(seq 200); do
      xdotool search --name "^Dactyl$" >/dev/null 2>&1 && break
      sleep 0.1
    done
    xdotool mousemove 240 160
    frames 2
    press "$key"
    read -r frame _ < <(frame_beacon)
    ((frame < ${FRAMES:-300} - 10)) || fail "$key came too late for the run ($name, frame $frame)"
  fi
  wait "$p" || fail "the player failed ($name)"
}
# (The segments: the skinned hand is slow without a GPU; the renderer's
# tests mirror the skin.)
play switched key F8 --mesh segments
play left --left --mesh segments
play right --mesh segments
cmp -s "$work/switched.png" "$work/left.png" ||
  fail "after F8 the player does not show the same left hand as --left"
cmp -s "$work/switched.png" "$work/right.png" && fail "F8 changed nothing"
# F9: the rigid segments, as --mesh segments draws them (the first letter's
# hold: 120 frames).
FRAMES=120 play segments_key key F9
FRAMES=120 play segments --mesh segments
FRAMES=120 play skin
cmp -s "$work/segments_key.png" "$work/segments.png" ||
  fail "after F9 the player does not show the segments as --mesh segments does"
cmp -s "$work/segments.png" "$work/skin.png" && fail "--mesh segments drew the skinned hand"

export HOME="$work/home"
mkdir -p "$HOME"
log="$work/editor.log"
start_editor --tab word --word "Hello" > "$log"
press ctrl+l
settle
click 305 767  # Export glTF... (the word panel)
press Return
wait_for_line "^exported $HOME/hello.glb" "$log" || true
grep -q "^exported $HOME/hello.glb" "$log" || fail "no glTF export reported: $(cat "$log")"
grep -aq '"hand":"left"' "$HOME/hello.glb" || fail "after Ctrl+L the export is not a left hand"
quit_editor
echo "left hand test: 4 passed, 0 failed"
