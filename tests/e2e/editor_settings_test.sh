#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Edit -> Alphabet settings through real input (xdotool under Xvfb): the
# name typed, a hold of 99 s typed past its limit and -5 typed as the
# word pause, confirmed with Enter, saved: alphabet.json holds the name,
# the limit (10) and the floor (0) and still loads. Ctrl+Z undoes the
# settings as one step. Esc cancels what was typed; an empty name cannot be
# confirmed. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_settings_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
manifest="$work/alphabet/alphabet.json"
# value KEY: the manifest's name, or timing setting KEY.
value() {
  python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); k=sys.argv[2]
print(m["name"] if k=="name" else m.get("timing",{}).get(k))' "$manifest" "$1"
}
open_settings() {
  xdotool mousemove 67 11 click 1
  settle
  xdotool mousemove 120 85 click 1
  settle
}
# field Y TEXT: clicks the dialog's field at height Y and types TEXT over it.
field() {
  xdotool mousemove 550 "$1" click 1
  settle
  press ctrl+a
  press ctrl+a
  xdotool type --delay 120 -- "$2"
  settle
}
start_editor

open_settings
press ctrl+a  # The name field has the focus (twice: a slow frame may drop the first).
press ctrl+a
xdotool type --delay 120 "Fixture two"
field 423 99
field 475 -5
press Return
save
[[ "$(value name)" == "Fixture two" ]] || fail "the name saved is '$(value name)'"
[[ "$(value hold)" == 10* ]] || fail "a hold typed as 99 s saved as '$(value hold)', not the limit 10"
[[ "$(value word_pause)" == 0* ]] || fail "-5 saved as word pause '$(value word_pause)'"
"$editor" "$work/alphabet" --frames 2 >"$work/load.txt" 2>&1 ||
  fail "the saved settings do not load: $(cat "$work/load.txt")"
grep -q "alphabet.json.*error" "$work/load.txt" && fail "alphabet.json: $(cat "$work/load.txt")"

# One undo step brings every setting back.
press ctrl+z
save
[[ "$(value name)" == "Test fixture" ]] || fail "Ctrl+Z left the name '$(value name)'"
[[ "$(value hold)" != 10* ]] || fail "Ctrl+Z left the hold at the limit"

# Esc cancels what was typed.
open_settings
press ctrl+a
press ctrl+a
xdotool type --delay 120 "Cancelled"
press Escape
save
[[ "$(value name)" == "Test fixture" ]] || fail "Esc kept the typed name '$(value name)'"

# An empty name: Enter does not confirm, the dialog stays; Esc leaves it.
open_settings
press ctrl+a  # Twice: on a slow frame the first may come before the field has the focus.
press ctrl+a BackSpace Return Escape
save
[[ "$(value name)" == "Test fixture" ]] || fail "an empty name was confirmed: '$(value name)'"
quit_editor
echo "editor settings test: 1 passed, 0 failed"
