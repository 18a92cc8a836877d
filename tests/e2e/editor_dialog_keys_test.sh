#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The editor's window and dialogs as a desktop user expects (xdotool under
# Xvfb): opened at its default 1600x900 on a 1280x800 screen, the window
# fits the screen (it did not: the Phase panel was off it); File -> New
# alphabet takes the folder typed with Enter (it took only a click on
# Create); Esc closes it and the export dialog without doing anything (it
# closed no dialog). Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_dialog_keys_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
"$editor" "$work/alphabet" --word "aba" > "$work/out.txt" &
pid=$!
for _ in $(seq 100); do xdotool search --name "Dactyl editor" >/dev/null 2>&1 && break; sleep 0.1; done
sleep 1
window="$(xdotool search --name "Dactyl editor" | head -1)"
read -r w h < <(xdotool getwindowgeometry "$window" | sed -n 's/.*Geometry: \([0-9]*\)x\([0-9]*\).*/\1 \2/p')
((w <= 1280 && h <= 800)) || fail "the window is ${w}x${h} on a 1280x800 screen"
menu_item() {  # menu_item Y: File, then the item at height Y
  xdotool mousemove 23 11 sleep 0.2 mousedown 1 sleep 0.15 mouseup 1 sleep 0.5 \
          mousemove 65 "$1" sleep 0.3 mousedown 1 sleep 0.15 mouseup 1 sleep 0.8
}
# Export word as glTF, Esc: nothing exported, and the dialog is gone (the
# New alphabet dialog below could not open behind it).
menu_item 147
press Escape
sleep 1
# New alphabet, Esc: nothing created, the dialog gone.
menu_item 104
xdotool type "$work/never"
press Escape
sleep 0.5
# New alphabet, Enter: created.
menu_item 104
press ctrl+a
xdotool type "$work/made"
press Return
for _ in $(seq 100); do [[ -e "$work/made/alphabet.json" ]] && break; sleep 0.2; done
[[ -e "$work/made/alphabet.json" ]] || fail "Enter in New alphabet created nothing: $(ls "$work")"
[[ ! -e "$work/never" ]] || fail "Esc in New alphabet created the folder"
grep -q "^exported" "$work/out.txt" && fail "Esc in the export dialog exported"
quit_editor
echo "editor dialog keys test: 1 passed, 0 failed"
