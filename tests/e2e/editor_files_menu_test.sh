#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The File menu's folders (xdotool under Xvfb): a typed folder opens; Open
# recent on the second entry, twice, keeps a recent list of exactly the two
# folders (it used to open from an entry of the list while changing it,
# and wrote heap garbage into recent.txt; the sanitizer build runs this
# too); a typed folder that does not exist is refused with a message and
# leaves the open alphabet as it was, creating nothing. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_files_menu_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
cp -r "$fixture" "$work/second"
recent="$work/config/dactyl/recent.txt"
title() { xdotool getwindowname "$(xdotool search --name "Dactyl editor" | head -1)"; }
# type_folder PATH: File, the folder field, PATH, Enter.
type_folder() {
  press Escape
  settle
  click 23 11   # File
  click 120 61  # The folder field
  press ctrl+a
  press ctrl+a
  xdotool type "$1"
  press Return
}
# open_recent N: File, Open recent, its Nth entry.
open_recent() {
  press Escape  # Whatever menu is open.
  settle
  click 23 11   # File
  hover 60 38   # Open recent
  hover 450 38
  hover 450 $((18 + 20 * $1))
  [[ -n "${SHOT:-}" ]] && import -window root "$SHOT.$1.png"
  xdotool click 1
}
first_recent() {  # first_recent PATH: until recent.txt starts with PATH (20 s)
  for _ in $(seq 100); do [[ "$(head -1 "$recent" 2>/dev/null)" == "$1" ]] && return 0; sleep 0.2; done
  fail "recent.txt does not start with $1: $(head -c 500 "$recent" | cat -v)"
}
start_editor > "$work/out.txt"
type_folder "$work/second"
first_recent "$work/second"
open_recent 2
first_recent "$work/alphabet"
open_recent 2
first_recent "$work/second"
settle
[[ "$(cat "$recent")" == "$work/second"$'\n'"$work/alphabet" ]] ||
  fail "recent.txt holds more than the two folders: $(head -c 500 "$recent" | cat -v)"

type_folder "$work/missing"
wait_for_line "^Not opened: $work/missing: error: no such alphabet folder" "$work/out.txt" ||
  fail "a missing folder gave no message: $(cat "$work/out.txt")"
[[ "$(title)" == "Dactyl editor — Test fixture" ]] || fail "the open alphabet was replaced: $(title)"
[[ ! -e "$work/missing" ]] || fail "a missing folder was created"
# File -> New alphabet: the folder typed and Create clicked at once, as a
# fast typist does. Repeated letters take a frame each, so the click comes
# while the text is still on its way; it must wait for it (it used to
# overtake it and create "newalphaaa" for "newalphaaaaaa").
press Escape
settle
click 23 11    # File
click 65 104   # New alphabet...
click 600 372  # Its folder field
xdotool type "$work/newalphaaaaaa"
xdotool mousemove 416 450 click 1  # Create
for _ in $(seq 100); do [[ -e "$work/newalphaaaaaa/alphabet.json" ]] && break; sleep 0.2; done
[[ -e "$work/newalphaaaaaa/alphabet.json" ]] ||
  fail "New alphabet did not create newalphaaaaaa: $(ls "$work")"
[[ "$(ls -d "$work"/newalpha* | wc -l)" == 1 ]] || fail "a click overtook the typed name: $(ls "$work")"
echo "editor files menu test: 1 passed, 0 failed"
