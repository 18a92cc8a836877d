#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The editor's window and dialogs as a desktop user expects (xdotool under
# Xvfb): opened at its default 1600x900 on a 1280x800 screen, the window
# fits the screen (it did not: the Phase panel was off it); File -> New
# alphabet takes the folder typed with Enter (it took only a click on
# Create); Esc closes it and the export dialog without doing anything (it
# closed no dialog); while a dialog asks, Ctrl+Z, Ctrl+S and Ctrl+Q wait
# (an undo and a save went on behind "Unsaved changes", so its Save wrote
# another version than the one it asked about); Enter in it saves and
# quits. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_dialog_keys_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
"$editor" "$work/alphabet" --samples 0 --word "aba" > "$work/out.txt" &
pid=$!
for _ in $(seq 100); do xdotool search --name "Dactyl editor" >/dev/null 2>&1 && break; sleep 0.1; done
sleep 1
window="$(xdotool search --name "Dactyl editor" | head -1)"
read -r w h < <(xdotool getwindowgeometry "$window" | sed -n 's/.*Geometry: \([0-9]*\)x\([0-9]*\).*/\1 \2/p')
((w <= 1280 && h <= 800)) || fail "the window is ${w}x${h} on a 1280x800 screen"
menu_item() {  # menu_item Y: File, then the item at height Y
  click 23 11
  click 65 "$1"
}
# Export word as glTF, Esc: nothing exported, and the dialog is gone (the
# New alphabet dialog below could not open behind it).
menu_item 147
press Escape
settle
# New alphabet, Esc: nothing created, the dialog gone.
menu_item 104
xdotool type "$work/never"
press Escape
settle
# New alphabet, Enter: created.
menu_item 104
press ctrl+a
press ctrl+a
xdotool type "$work/made"
press Return
for _ in $(seq 100); do [[ -e "$work/made/alphabet.json" ]] && break; sleep 0.2; done
[[ -e "$work/made/alphabet.json" ]] || fail "Enter in New alphabet created nothing: $(ls "$work")"
[[ ! -e "$work/never" ]] || fail "Esc in New alphabet created the folder"
grep -q "^exported" "$work/out.txt" && fail "Esc in the export dialog exported"
# An unsaved edit (the first phase slider typed), Ctrl+Q: the Unsaved
# changes dialog. Ctrl+Z, Ctrl+S and Ctrl+Q under it change nothing.
# (The alphabet open is the one New alphabet made.)
window="$(xdotool search --name "Dactyl editor" | head -1)"
made_a="$(cat "$work/made/A.xml")"
# type_first_slider VALUE: Ctrl+click the first phase slider, type VALUE,
# Enter; until the title marks the edit.
type_first_slider() {
  xdotool keydown ctrl mousemove 990 100 mousedown 1 sleep 0.15 mouseup 1 keyup ctrl
  settle
  press ctrl+a "$1" Return
  for _ in $(seq 50); do [[ "$(xdotool getwindowname "$window")" == *" *" ]] && break; sleep 0.1; done
  [[ "$(xdotool getwindowname "$window")" == *" *" ]] || fail "typing $1 in a phase slider made no edit"
}
type_first_slider 4
press ctrl+q
settle
kill -0 "$pid" 2>/dev/null || fail "Ctrl+Q quit with unsaved changes"
press ctrl+z ctrl+s ctrl+q
settle
kill -0 "$pid" 2>/dev/null || fail "Ctrl+Q under the Unsaved changes dialog quit"
[[ "$(xdotool getwindowname "$window")" == *" *" ]] ||
  fail "Ctrl+Z or Ctrl+S under the Unsaved changes dialog acted: $(xdotool getwindowname "$window")"
[[ "$(cat "$work/made/A.xml")" == "$made_a" ]] || fail "Ctrl+S under the dialog saved A.xml"
# Esc: the dialog gone, the shortcuts work again.
press Escape
settle
press ctrl+z
for _ in $(seq 50); do [[ "$(xdotool getwindowname "$window")" != *" *" ]] && break; sleep 0.1; done
[[ "$(xdotool getwindowname "$window")" != *" *" ]] || fail "Ctrl+Z after the dialog did not undo"
# Another edit, Ctrl+Q, Enter: Enter is the dialog's Save; the editor
# saves and quits.
type_first_slider 5
press ctrl+q
settle
press Return
for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && fail "Enter in Unsaved changes did not save and quit"
wait "$pid" || fail "the editor exited with an error"
[[ "$(cat "$work/made/A.xml")" != "$made_a" ]] || fail "Enter in Unsaved changes did not save A.xml"
echo "editor dialog keys test: 3 passed, 0 failed"
