#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Authoring letters beyond A-Z through real input (xdotool under Xvfb):
#  1. on the fixture: the letter panel's Add button, a name typed into its
#     dialog ("Ä" with Shift, then "sch"), Enter, Ctrl+S. The manifest lists
#     them, their files are named after them and validate against the DTD;
#     "ä" is refused (the alphabet has Ä); the runtime spells the saved
#     alphabet with them: "Schäl" is sch, Ä, L.
#  2. on a copy of the German alphabet without Ö: Ö's gesture made as the
#     German alphabet's is — Duplicate O (named "oe": typing non-ASCII is
#     part 1's), duplicate its hold, type Down/up -5 cm into the new hold
#     and the release, Ctrl+S — must give the bundled Ö's values.
# The keymap gets a key for ä/Ä (a spare keycode, as on a German keyboard)
# while the editor is running: xdotool would otherwise remap a key for an
# instant per character, which a slow window (ASan) misses. (The change is
# made after the editor connects, which also holds when Xvfb is run
# without -noreset and resets its keymap whenever its last client leaves.)
# Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_author_test.sh EDITOR FIXTURE DTD DACTYL GERMAN
dactyl="$4"
german="$5"
source "$(dirname "$0")/editor_common.sh"
# name_dialog X Y [--shift] TEXT: click the button at X,Y, clear its name
# field, type TEXT (with Shift held: upper case, as on a German keyboard),
# Enter.
name_dialog() {
  local x="$1" y="$2" shifted=0
  shift 2
  [[ "$1" == --shift ]] && { shifted=1; shift; }
  click "$x" "$y"
  press ctrl+a BackSpace
  ((shifted)) && xdotool keydown Shift_L
  xdotool type --delay 150 "$1"
  ((shifted)) && xdotool keyup Shift_L
  settle
  press Return
  settle
}
# type_value X Y KEY...: Ctrl+click the slider at X,Y and type a value.
type_value() {
  xdotool mousemove "$1" "$2" keydown ctrl sleep 0.15 mousedown 1 sleep 0.15 mouseup 1 \
          sleep 0.15 keyup ctrl
  settle
  shift 2
  press "$@" Return
  settle
}

# 1. Adding letters beyond A-Z to the fixture.
start_editor
xmodmap -e "keycode 248 = adiaeresis Adiaeresis" || fail "xmodmap could not add a key for ä"
settle
manifest="$work/alphabet/alphabet.json"
name_dialog 25 83 --shift "ä"        # Add: Ä
name_dialog 25 83 "sch"              # Add: sch
name_dialog 25 83 "ä"                # Add: ä, refused...
press Escape                         # ...and left.
settle
save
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

# 2. Ö authored in the editor as the German alphabet's was.
rm -rf "$work/alphabet"
cp -r "$german" "$work/alphabet"
rm "$work/alphabet/Ö.xml"
grep -v '"letter": "Ö"' "$german/alphabet.json" | grep -v '"file": "Ö.xml"' |
  tr '\n' '\r' | sed 's/{\r *}, *\r//; s/,\r *{\r *}\r/\r/' | tr '\r' '\n' > "$manifest"
"$dactyl" check "$work/alphabet" --quiet > /dev/null || fail "the alphabet without Ö does not load"
start_editor
click 198 220    # O
name_dialog 44 109 "oe"              # Duplicate O as "oe" (placed after O)
click 12 262     # oe
click 60 430     # Phase 1 (hold)
click 44 477     # Duplicate the phase: the copy is the new hold
type_value 990 125 minus 5           # Down/up -5 cm
click 60 470     # Phase 3 (release)
type_value 990 125 minus 5
save
made="$work/alphabet/oe.xml"
[[ -f "$made" ]] || fail "no oe.xml was saved: $(ls "$work/alphabet")"
values() { grep -o '<[a-z_0-9]*>[^<]*' "$1"; }
diff <(values "$made") <(values "$german/Ö.xml") > "$work/diff" ||
  fail "the Ö made in the editor differs from the bundled one: $(cat "$work/diff")"
quit_editor
echo "editor author test: 2 passed, 0 failed"
