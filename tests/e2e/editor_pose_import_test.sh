#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# File -> Import pose through real input (xdotool under Xvfb): a file that
# is not there and one with 20 landmarks are refused in the dialog and
# change nothing (Esc closes it); the W hold's landmarks go into letter A's
# phase 1 as one undo step: saved, A.xml holds W's bent pinky and still
# validates; Ctrl+Z and Ctrl+S bring the old A.xml back. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_pose_import_test.sh EDITOR FIXTURE DTD LANDMARKS
source "$(dirname "$0")/editor_common.sh"
landmarks="$4"
a="$work/alphabet/A.xml"
original="$(cat "$a")"
# File (23, 11), then "Import pose from landmarks..." (the menu's last item).
import_pose() {
  settle         # What was typed before has reached the editor.
  click 23 11    # File
  click 120 232  # Import pose from landmarks...
  press ctrl+a
  press ctrl+a
  xdotool type "$1"
  settle
  press Return
  settle
}
start_editor > "$work/out.txt" 2>&1
import_pose "$work/missing.json"
grep -q "^Imported" "$work/out.txt" && fail "a missing file was imported"
press Escape
settle
printf '{"format": "dactyl-hand-landmarks", "version": 1, "space": "world",\n"landmarks": [%s[0, 0, 0]]}\n' \
  "$(for i in $(seq 19); do printf '[%d, 1, 0], ' "$i"; done)" > "$work/twenty.json"
import_pose "$work/twenty.json"
grep -q "^Imported" "$work/out.txt" && fail "a file of 20 landmarks was imported"
press Escape
settle
save
[[ "$(cat "$a")" == "$original" ]] || fail "a refused import changed A.xml"
import_pose "$landmarks"
wait_for_line "^Imported the pose into A, phase 1: rms [0-9.]+ mm" "$work/out.txt" \
  || fail "no import: $(cat "$work/out.txt")"
save
grep -qE "<pinky_1x>9[0-9]" "$a" || fail "A.xml's phase 1 is not the fitted W: $(cat "$a")"
xmllint --noout --dtdvalid "$dtd" "$a" || fail "the imported A.xml does not validate"
xdotool key ctrl+z
settle
save
[[ "$(cat "$a")" == "$original" ]] || fail "Ctrl+Z did not take the import back in one step"
quit_editor
echo "import pose: refused files change nothing, the fit lands in A as one undo step"
