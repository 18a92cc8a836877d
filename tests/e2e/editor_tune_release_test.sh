#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Gesture -> Tune release through real input (xdotool under Xvfb): on A,
# whose release is already free, it says so and changes nothing; on C it
# finds a better release, applied as one undo step while the editor keeps
# drawing: saved, C.xml's release phase is new and its hold is not, the
# file validates; Ctrl+Z brings the old release back. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_tune_release_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
c="$work/alphabet/C.xml"
# phase N FILE: the Nth <phase> element of FILE, on one line.
phase() { tr -d '\n ' <"$2" | sed 's|</phase>|&\n|g' | sed -n "${1}p"; }
click() {
  xdotool mousemove "$1" "$2" click 1
  settle
}
original="$(cat "$c")"
start_editor > "$work/out.txt" 2>&1

click 13 136  # A
click 55 585  # Tune release
wait_for_line "^A's release: 0 -> 0 .*already free" "$work/out.txt" ||
  fail "no word on A: $(cat "$work/out.txt")"

click 104 136  # C
click 55 585   # Tune release
wait_for_line "^C's release: 5 -> [0-4] letters" "$work/out.txt" ||
  fail "C's release was not tuned: $(grep release "$work/out.txt")"
save
[[ "$(phase 2 "$c")" != "$(phase 2 <(echo "$original"))" ]] || fail "C's release did not change"
[[ "$(phase 1 "$c")" == "$(phase 1 <(echo "$original"))" ]] || fail "tuning changed C's hold"
xmllint --noout --dtdvalid "$dtd" "$c" || fail "the tuned C.xml does not validate"
press ctrl+z
save
[[ "$(phase 2 "$c")" == "$(phase 2 <(echo "$original"))" ]] || fail "Ctrl+Z left the tuned release"
quit_editor
echo "editor tune release test: 1 passed, 0 failed"
