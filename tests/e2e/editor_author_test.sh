#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Authoring letters beyond A-Z through real input (xdotool under Xvfb): the
# letter panel's Add button, a name typed into its dialog ("Ä", then "sch"),
# Enter, Ctrl+S. The manifest lists the new letters, their files are named
# after them and validate against the DTD, a name the alphabet already has
# in another case ("ä") is refused, and the runtime spells the saved
# alphabet with them: "Schäl" is SCH, Ä, L.
# Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24" editor_author_test.sh EDITOR FIXTURE DTD DACTYL
dactyl="$4"
source "$(dirname "$0")/editor_common.sh"
hold() { xdotool keydown "$1" sleep 0.1 keyup "$1"; }
# add_letter [--shift] NAME: Add, type the name (with Shift held, as for an
# upper-case letter on a German keyboard), Enter.
add_letter() {
  local shift=0
  [[ "$1" == --shift ]] && { shift=1; shift; }
  xdotool mousemove 25 83 click 1   # The letter panel's Add button.
  sleep 0.5
  ((shift)) && xdotool keydown Shift_L
  xdotool type --delay 150 "$1"
  ((shift)) && xdotool keyup Shift_L
  sleep 0.3
  hold Return
  sleep 0.5
}
start_editor
add_letter --shift "ä"   # Ä
add_letter "sch"
add_letter "ä"    # Already there as Ä: the dialog refuses it...
hold Escape       # ...and Escape leaves it.
sleep 0.3
xdotool key ctrl+s
sleep 0.7
manifest="$work/alphabet/alphabet.json"
grep -q '"letter": "Ä"' "$manifest" || fail "the manifest lacks Ä: $(cat "$manifest")"
grep -q '"letter": "sch"' "$manifest" || fail "the manifest lacks sch"
[[ "$(grep -c '"letter": "[äÄ]"' "$manifest")" == 1 ]] || fail "ä was added beside Ä"
for f in "Ä.xml" "sch.xml"; do
  [[ -f "$work/alphabet/$f" ]] || fail "no $f was saved"
  xmllint --noout --dtdvalid "$dtd" "$work/alphabet/$f" || fail "$f does not validate"
done
quit_editor
spelled="$("$dactyl" spell "$work/alphabet" "Schäl")"
letters="$(echo "$spelled" | awk '$1 ~ /^[0-9]+$/ && $3 ~ /^[0-9.]+$/ {print $2}' | tr '\n' ' ')"
[[ "$letters" == "sch Ä L " ]] || fail "Schäl spelled as '$letters', not 'sch Ä L': $spelled"
echo "editor author test: 1 passed, 0 failed"
