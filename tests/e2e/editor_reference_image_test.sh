#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A letter's reference image through real input (xdotool under Xvfb): a
# path that is not there and a file that is no image are refused with a
# message (the editor goes on, nothing is saved); a PNG typed by its path
# becomes A's reference, kept relative to the alphabet folder; Beside and
# Ctrl+S write references.json (A.xml untouched); Ctrl+Z and Ctrl+S take
# Beside back. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_reference_image_test.sh EDITOR FIXTURE DTD IMAGE
source "$(dirname "$0")/editor_common.sh"
image="$4"
mkdir -p "$work/photos"
cp "$image" "$work/photos/letter_a.png"
sidecar="$work/alphabet/references.json"
a_before="$(cat "$work/alphabet/A.xml")"
# The Gesture panel's "Reference image" path field (under the phases'
# buttons), then Enter.
set_path() {
  xdotool mousemove 120 640 sleep 0.2 click 1 sleep 0.5
  # Ctrl+A twice, a moment apart: once seen, all is selected (in one CI run
  # under load the only one was lost and the path typed into the old one).
  press ctrl+a
  press ctrl+a
  settle
  press ctrl+a
  press ctrl+a
  # Slower than a frame, so that no character waits behind another.
  xdotool type --delay 120 "$1"
  settle
  press Return
  settle
}
start_editor > "$work/out.txt" 2>&1
set_path "$work/missing.png"
wait_for_line "^Reference image not set: image '.*/missing.png' not found" "$work/out.txt" \
  || fail "no message for a missing image: $(cat "$work/out.txt")"
set_path "$work/alphabet/A.xml"
wait_for_line "^Reference image not set: '.*/A.xml' is not a PNG or JPEG image" "$work/out.txt" \
  || fail "no message for a file that is no image: $(cat "$work/out.txt")"
kill -0 "$pid" 2>/dev/null || fail "the editor ended after a wrong path"
save
[[ -e "$sidecar" ]] && fail "a refused image wrote references.json: $(cat "$sidecar")"
set_path "$work/photos/letter_a.png"
wait_for_line "^Reference image of A: \.\./photos/letter_a\.png$" "$work/out.txt" \
  || fail "the image was not set: $(cat "$work/out.txt")"
# Beside (the radio button right of Behind).
xdotool mousemove 112 692 sleep 0.2 click 1
settle
save
[[ -e "$sidecar" ]] || fail "Ctrl+S wrote no references.json"
grep -q '"letter": "A"' "$sidecar" || fail "references.json lacks A: $(cat "$sidecar")"
grep -q '"image": "../photos/letter_a.png"' "$sidecar" || fail "wrong image: $(cat "$sidecar")"
grep -q '"placement": "beside"' "$sidecar" || fail "Beside was not saved: $(cat "$sidecar")"
[[ "$(cat "$work/alphabet/A.xml")" == "$a_before" ]] || fail "the reference image changed A.xml"
xdotool mousemove 640 300 sleep 0.2  # Off the text field: Ctrl+Z is the editor's.
xdotool key ctrl+z
settle
save
grep -q '"placement": "behind"' "$sidecar" || fail "Ctrl+Z did not take Beside back: $(cat "$sidecar")"
quit_editor
echo "reference image: wrong paths refused with a message, the image saved in references.json"
