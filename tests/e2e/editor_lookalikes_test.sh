#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Look-alikes tab through real input (xdotool under Xvfb): Check finds
# the fixture's one pair, E / O, as `dactyl check --confusable` does, once
# for one press; a click on it selects E with O as a blue ghost
# over it, read back from the screen; with O deleted, a click on the pair
# says so and shows no ghost. Started with another hand (--hand: the WebXR
# hand), the check finds the same, to the tenth of a millimetre and of a
# per cent: it judges the alphabet with the bundled hand, as the CLI. Run
# by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_lookalikes_test.sh EDITOR FIXTURE DTD WEBXR MAP
webxr="$4"
map="$5"
source "$(dirname "$0")/editor_common.sh"
blue_pixels() {
  xdotool mousemove 700 300  # No tooltip.
  sleep 1
  count_pixels 630x520+250+40 "b > r + 25 && b > 120"
}
# check: the Look-alikes tab, Check look-alikes. (It used to be pressed
# twice, the second press meant to fall on the disabled button while the
# check ran; with the 27,452-triangle skin the fixture's check can end
# within the two frames between the presses, and then a second run is
# right.)
check() {
  xdotool mousemove 1093 41 click 1  # The Look-alikes tab.
  settle
  xdotool mousemove 950 70 click 1   # Check look-alikes.
}
found="^1 of 45 pairs of letters look alike; closest: [^,]+, [0-9.]+ mm, [0-9.]+ % overlap$"

start_editor --hand "$webxr" --hand-map "$map" > "$work/webxr.txt" 2>&1
check
wait_for_line "$found" "$work/webxr.txt" ||
  fail "wearing the WebXR hand, the check did not report one pair: $(cat "$work/webxr.txt")"
quit_editor

start_editor > "$work/out.txt" 2>&1
check
wait_for_line "$found" "$work/out.txt" ||
  fail "the check did not report one pair: $(cat "$work/out.txt")"
[[ "$(grep "look alike" "$work/out.txt")" == "$(grep "look alike" "$work/webxr.txt")" ]] ||
  fail "the worn hand changed the check: $(grep "look alike" "$work/out.txt" "$work/webxr.txt")"
sleep 1
(($(grep -c "pairs of letters look alike" "$work/out.txt") == 1)) || fail "one press, two checks ran"
before="$(blue_pixels)"
xdotool mousemove 940 183 click 1  # The pair.
ghost="$(blue_pixels)"
((ghost > before + 1500)) || fail "no ghost of O after a click on E / O ($before, then $ghost)"

# O deleted (Ctrl+Z could bring it back): the pair no longer shows it.
delete_letter 151 178  # O
xdotool mousemove 940 183 click 1  # The pair again.
after="$(blue_pixels)"
kill -0 "$pid" 2>/dev/null || fail "the editor died"
((after < ghost / 4)) || fail "a deleted letter's ghost showed ($after blue pixels)"
echo "editor look-alikes test: 1 passed, 0 failed"
