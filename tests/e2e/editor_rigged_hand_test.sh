#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# View -> Hand mesh -> A rigged hand... through real input (xdotool under
# Xvfb): a file that does not exist and a mapping file that is not JSON
# are refused in the dialog with the file and what is wrong, and the hand
# drawn stays; the WebXR generic hand with its bundled mapping is worn (the
# viewport shows another hand), and The bundled hand brings ours back.
# Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_rigged_hand_test.sh EDITOR FIXTURE DTD WEBXR MAP
webxr="$4"
map="$5"
source "$(dirname "$0")/editor_common.sh"
log="$work/editor.log"
# The viewport's middle, for comparing the hands drawn.
viewport() { import -window root -crop 400x300+440+180 +repage "$work/$1.png"; }
hand_menu() {  # hand_menu Y: View, Hand mesh, the item at height Y
  press Escape
  settle
  click 111 11
  hover 140 202
  hover 470 202
  click 470 "$1"
}
# wear HAND MAP: the dialog's two fields typed, Enter. The click on the
# mapping file's field puts the cursor in the middle of what it holds:
# the hurried Ctrl+A must still select all of it.
wear() {
  hand_menu 246  # A rigged hand (glTF)...
  press ctrl+a
  xdotool type "$1"
  click 600 445  # The mapping file's field
  select_all
  [[ -n "$2" ]] && xdotool type "$2"
  press Return
}

start_editor > "$log"
viewport bundled
wear "$work/nothing.glb" ""
wait_for_line "^Hand not changed: $work/nothing.glb: error: cannot open" "$log" ||
  fail "a missing hand file gave no message: $(cat "$log")"
press Escape
echo '{ "format": "dactyl-hand-map", "version": 1,' > "$work/broken.map.json"
wear "$webxr" "$work/broken.map.json"
wait_for_line "^Hand not changed: $work/broken.map.json" "$log" ||
  fail "a broken mapping file gave no message: $(cat "$log")"
press Escape
settle
viewport still
[[ "$(compare -metric AE "$work/bundled.png" "$work/still.png" null: 2>&1)" -lt 2000 ]] ||
  fail "a refused hand changed the hand drawn"

wear "$webxr" "$map"
wait_for_line "^Hand mesh: $webxr \([0-9]+ vertices, [0-9]+ joints\)" "$log" ||
  fail "the WebXR hand was not worn: $(cat "$log")"
settle
viewport webxr
differ="$(compare -metric AE "$work/bundled.png" "$work/webxr.png" null: 2>&1 || true)"
((differ > 5000)) || fail "the viewport shows the same hand after wearing the WebXR one ($differ pixels differ)"

hand_menu 266  # The bundled hand
wait_for_line "^Hand mesh: the bundled hand" "$log" || fail "the bundled hand did not come back: $(cat "$log")"
settle
viewport back
[[ "$(compare -metric AE "$work/bundled.png" "$work/back.png" null: 2>&1 || true)" -lt 2000 ]] ||
  fail "the bundled hand came back otherwise than it was"
press Escape
settle
quit_editor
echo "editor rigged hand test: 1 passed, 0 failed"
