#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The desktop's file chooser behind the Browse buttons (xdotool under Xvfb,
# where there is no portal: GTK's own chooser window, found by its title;
# a path typed into it with Ctrl+L). Export glTF: a cancelled chooser
# leaves the field as it was (Enter exports to the path it held); a chosen
# file goes into the field, Enter exports there, and the next export
# starts in that folder. The word preview's text file; File -> Browse,
# whose folder comes back in the Open dialog, Enter opens it; the folders
# are kept a kind each. Without a display for GTK the Browse button says
# so and a typed folder still opens. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_file_chooser_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
export HOME="$work/home" GSETTINGS_BACKEND=memory NO_AT_BRIDGE=1
mkdir -p "$HOME" "$work/out"
cp -r "$fixture" "$work/second"
printf 'Bach\n' > "$work/words.txt"
log="$work/editor.log"
last="$work/config/dactyl/last-folders.txt"
recent="$work/config/dactyl/recent.txt"

click() {  # click X Y: held across a frame, as a hand clicks.
  xdotool mousemove "$1" "$2" sleep 0.2 mousedown 1 sleep 0.15 mouseup 1
}
editor_window() { xdotool search --name "Dactyl editor" | head -1; }
# chooser TITLE: the file chooser's window, once it is shown (20 s).
chooser() {
  for _ in $(seq 100); do
    xdotool search --onlyvisible --name "^$1\$" 2>/dev/null | head -1 | grep . && return 0
    sleep 0.2
  done
  fail "no file chooser titled '$1': $(cat "$log")"
}
# in_chooser TITLE KEY...: the chooser takes the keyboard and KEYs; then
# until it is gone, and the keyboard is back in the editor.
in_chooser() {
  local title="$1" window
  window="$(chooser "$title")"
  shift
  sleep 1  # Its first drawing and its folder's listing.
  xdotool windowfocus "$window"
  sleep 0.3
  "$@"
  for _ in $(seq 50); do
    xdotool search --onlyvisible --name "^$title\$" >/dev/null 2>&1 || break
    sleep 0.2
  done
  xdotool windowfocus "$(editor_window)"
  settle
}
# type_path PATH: Ctrl+L (the location; in a save chooser the name), PATH, Enter.
type_path() {
  press ctrl+l ctrl+a
  xdotool type --delay 120 "$1"
  sleep 0.3
  press Return
}
export_gltf() { click 305 767; settle; }  # The word panel's Export glTF...
exported() {  # exported PATH: the editor said so and the file is a glTF.
  wait_for_line "^exported $1\$" "$log" || fail "not exported to $1: $(cat "$log")"
  [[ "$(head -c 4 "$1")" == glTF ]] || fail "$1 is not a binary glTF file"
}

start_editor --tab word --word "Hello" > "$log" 2>&1

# Cancel: the field keeps its path, and Enter exports there.
export_gltf
click 852 405  # Browse... beside the path.
title="Export the word as glTF"
in_chooser "$title" press Escape
wait_for_line "^browse: cancelled" "$log" || fail "the chooser was not cancelled: $(cat "$log")"
press Return
exported "$HOME/hello.glb"

# A file chosen: in the field, and Enter exports to it.
export_gltf
click 852 405
in_chooser "$title" type_path "$work/out/chosen.glb"
wait_for_line "^browse: chose $work/out/chosen.glb" "$log" || fail "nothing chosen: $(cat "$log")"
press Return
exported "$work/out/chosen.glb"
# The next export starts in the folder last used.
export_gltf
press Return
exported "$work/out/hello.glb"

# The word preview's text file: chosen, loaded with Enter (the word it
# holds names the next export).
click 450 740
title="Text file to spell"
in_chooser "$title" type_path "$work/words.txt"
press Return
settle
export_gltf
press Return
exported "$work/out/bach.glb"

# File -> Browse: the folder comes back in the Open dialog; Enter opens it.
press Escape
click 23 11
settle
click 335 61
title="Open an alphabet folder"
in_chooser "$title" type_path "$work/second"
wait_for_line "^browse: chose $work/second" "$log" || fail "no folder chosen: $(cat "$log")"
press Return
for _ in $(seq 50); do [[ "$(head -1 "$recent" 2>/dev/null)" == "$work/second" ]] && break; sleep 0.2; done
[[ "$(head -1 "$recent" 2>/dev/null)" == "$work/second" ]] ||
  fail "the chosen folder was not opened: $(cat "$recent" "$log")"
[[ "$(cat "$last")" == "alphabet"$'\t'"$work"$'\n'"export"$'\t'"$work/out"$'\n'"text"$'\t'"$work" ]] ||
  fail "the last folders are not kept a kind each: $(cat -A "$last")"
quit_editor

# No display for GTK (its backend has none; the window has one): the
# Browse button says so, and a typed folder still opens.
GDK_BACKEND=wayland WAYLAND_DISPLAY= start_editor > "$log" 2>&1
click 23 11
settle
click 335 61
wait_for_line "^browse: no display for GTK" "$log" || fail "no reason given: $(cat "$log")"
click 120 61
settle
select_all
xdotool type --delay 120 "$work/second"
press Return
for _ in $(seq 50); do [[ "$(head -1 "$recent")" == "$work/second" ]] && break; sleep 0.2; done
[[ "$(head -1 "$recent")" == "$work/second" ]] || fail "the typed folder did not open: $(cat "$log")"
[[ -n "${SHOT:-}" ]] && import -window root "$SHOT"
quit_editor
echo "editor file chooser test: 1 passed, 0 failed"
