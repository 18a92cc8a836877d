#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Faster posing through real input (xdotool under Xvfb): Paste part before
# anything is copied does nothing; B's hold copied, then L's hold gets only
# B's thumb (Paste part -> Thumb) and then the Fist preset; Ctrl+Z undoes
# the preset alone, a second Ctrl+Z the pasted thumb. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_presets_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
l="$work/alphabet/L.xml"
# first DOF FILE: DOF's value in the file's first phase (the hold).
first() { grep -m1 "<$1>" "$2" | sed "s/.*<$1>\([^<]*\)<.*/\1/"; }
click() {
  xdotool mousemove "$1" "$2" click 1
  settle
}
start_editor
original="$(cat "$l")"

click 100 178  # L
click 127 555  # Paste part..., disabled: nothing copied yet.
click 150 631  # Where its Thumb item would be.
press ctrl+s
settle
[[ "$(cat "$l")" == "$original" ]] || fail "Paste part changed L with nothing copied"

click 58 136   # B
click 52 529   # Copy phase
click 100 178  # L
click 127 555  # Paste part...
click 150 631  # Thumb
save
[[ "$(first thumb_1x "$l")" == 45 && "$(first thumb_2x "$l")" == 30 ]] ||
  fail "L's thumb is not B's: thumb_1x $(first thumb_1x "$l"), thumb_2x $(first thumb_2x "$l")"
[[ "$(first thumb_1z "$l")" == 0 ]] || fail "L's thumb_1z is $(first thumb_1z "$l"), not B's 0"
[[ "$(first index_1x "$l")" == 0 ]] || fail "Paste part -> Thumb changed the index too"

click 35 555   # Preset...
click 70 631   # Fist
save
[[ "$(first index_1x "$l")" == 90 && "$(first pinky_2x "$l")" == 95 ]] ||
  fail "the Fist preset left index_1x $(first index_1x "$l"), pinky_2x $(first pinky_2x "$l")"
xmllint --noout --dtdvalid "$dtd" "$l" || fail "L.xml does not validate"

press ctrl+z
save
[[ "$(first index_1x "$l")" == 0 && "$(first thumb_1x "$l")" == 45 ]] ||
  fail "one Ctrl+Z should undo the preset alone: index_1x $(first index_1x "$l")"
press ctrl+z
save
diff <(echo "$original") "$l" || fail "two Ctrl+Z did not bring L back"
quit_editor
echo "editor presets test: 1 passed, 0 failed"
