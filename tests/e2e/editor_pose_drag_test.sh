#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Posing in the viewport through real input (xdotool under Xvfb): the
# fixture's A is a fist with the thumb up; a left drag from the thumb's tip
# moves only the thumb's DOFs (saved, tenths of a degree, still valid), and
# Ctrl+Z takes the whole drag back in one step; a drag that starts beside
# the hand turns the camera and changes nothing; with Shift held, the drag
# moves the wrist too, still no other finger. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_pose_drag_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
a="$work/alphabet/A.xml"
original="$(cat "$a")"
values() { grep -o "<$1>[^<]*" "$a" | head -1 | cut -d'>' -f2; }
# drag X0 Y0 DX DY: press, ten moves, release (held across frames).
drag() {
  hover "$1" "$2"
  xdotool mousedown 1
  settle  # The press is taken where the drag starts.
  for i in $(seq 1 10); do
    xdotool mousemove $(($1 + $3 * i / 10)) $(($2 + $4 * i / 10))
    sleep 0.12
  done
  settle  # The last move is seen before the release.
  xdotool mouseup 1
  settle
}
start_editor
# Beside the hand: the camera turns, the letter stays.
drag 400 450 60 0
save
[[ "$(cat "$a")" == "$original" ]] || fail "a drag beside the hand changed A.xml"
xdotool key ctrl+z  # Nothing to undo but the camera, which undo leaves alone.
settle
# Back to the viewer's view (View menu, first item), then drag the thumb tip.
click 111 11  # View
click 150 38  # Viewer's view
drag 618 200 80 100
save
thumb="$(values thumb_2x)"
[[ "$thumb" != "0" ]] || fail "the drag did not bend the thumb: $(cat "$a")"
[[ "$thumb" =~ ^-?[0-9]+(\.[0-9])?$ ]] || fail "thumb_2x is not in tenths of a degree: $thumb"
[[ "$(values index_1x)" == "90" && "$(values wrist_x)" == "0" ]] \
  || fail "the drag moved more than the thumb: $(cat "$a")"
xmllint --noout --dtdvalid "$dtd" "$a" || fail "the posed A.xml does not validate"
xdotool key ctrl+z
settle
save
[[ "$(cat "$a")" == "$original" ]] || fail "Ctrl+Z did not take the drag back in one step"
# With Shift held the same drag moves the wrist too.
xdotool keydown shift
drag 618 200 80 100
xdotool keyup shift
save
[[ "$(values wrist_x)" != "0" || "$(values wrist_z)" != "0" ]] \
  || fail "a Shift drag left the wrist: $(cat "$a")"
[[ "$(values index_1x)" == "90" ]] || fail "a Shift drag moved another finger: $(cat "$a")"
xmllint --noout --dtdvalid "$dtd" "$a" || fail "the Shift-posed A.xml does not validate"
quit_editor
echo "pose drag: the thumb follows the pointer, one undo step, beside the hand only the camera turns"
