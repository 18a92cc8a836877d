#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Two views and a compared letter through real input (xdotool under Xvfb),
# read back from the screen: View -> Second view -> Side view puts a second
# hand in the viewport's right half; Compare with -> Side by side, C shows
# another hand there; As a ghost draws C, blue, over A; deleting C while it
# is compared takes the ghost away and the editor goes on; the same letter
# of another alphabet (the bundled international one) shows as the ghost,
# and a folder that is not there is refused. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_views_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
# count GEOMETRY CONDITION: count_pixels once the last input was taken.
count() {
  settle
  count_pixels "$1" "$2"
}
skin="(r > 150 && r - b > 35)"
blue="(b > r + 25 && b > 120)"
right_half="300x520+580+40"  # The viewport's right half, under the caption.
# menu ITEM_Y SUB_Y: View -> the submenu at ITEM_Y -> its item at SUB_Y.
menu() {
  click 111 11
  hover 140 "$1"
  hover 480 "$1"
  click 480 "$2"
}
start_editor > "$work/out.txt" 2>&1
one="$(count "$right_half" "$skin")"
menu 226 246  # Second view -> Side view
two="$(count "$right_half" "$skin")"
((two > one + 2000)) || fail "no second hand on the right: $one skin pixels before, $two after"
convert "$work/screen.png" -crop "$right_half" +repage "$work/side.png"

menu 246 286  # Compare with -> Side by side
menu 246 374  # Compare with -> C
beside="$(count "$right_half" "$skin")"
convert "$work/screen.png" -crop "$right_half" +repage "$work/compared.png"
((beside > one + 2000)) || fail "no hand of C on the right: $beside skin pixels"
blue_beside="$(count_pixels "630x520+250+40" "$blue")"
((blue_beside < 500)) || fail "side by side drew a ghost too ($blue_beside blue pixels)"
differ="$(compare -metric AE -fuzz 10% "$work/side.png" "$work/compared.png" null: 2>&1 || true)"
((${differ%%.*} > 3000)) || fail "C beside A looks like A's side view ($differ pixels differ)"

menu 246 266  # Compare with -> As a ghost over the hand
ghost="$(count "630x520+250+40" "$blue")"
((ghost > 1500)) || fail "no blue ghost of C over A ($ghost blue pixels)"

# C deleted while compared: no ghost, no crash; Ctrl+Z brings both back.
delete_letter 104 136  # C
click 13 136  # A
gone="$(count "630x520+250+40" "$blue")"
kill -0 "$pid" 2>/dev/null || fail "the editor died when the compared letter was deleted"
((gone < ghost / 4)) || fail "the ghost of a deleted letter stayed ($gone blue pixels)"
press ctrl+z
click 13 136  # A
back="$(count "630x520+250+40" "$blue")"
((back > 1500)) || fail "undoing the delete did not bring the ghost back ($back)"

# The same letter in another alphabet: a folder that is not there is
# refused in the dialog; the bundled international alphabet's A then shows
# as the ghost over the fixture's A.
menu 246 246   # Compare with -> None
menu 246 310   # Compare with -> The same letter in another alphabet...
press ctrl+a
xdotool type "$work/nowhere"
press Return
wait_for_line "^Not compared: .*nowhere" "$work/out.txt" || fail "no word on a missing folder"
grep -q "^Comparing with" "$work/out.txt" && fail "a missing folder was compared with"
settle  # The field takes the keyboard back a frame or two later.
press ctrl+a
xdotool type "international"
press Return
wait_for_line "^Comparing with International manual alphabet" "$work/out.txt" ||
  fail "the international alphabet was not read: $(cat "$work/out.txt")"
other="$(count "630x520+250+40" "$blue")"
((other > 1500)) || fail "no ghost of the international A ($other blue pixels)"
kill -0 "$pid" || fail "the editor died"
echo "editor views test: 1 passed, 0 failed"
