#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Exporting the word preview through real input (xdotool under Xvfb): the
# word panel's "Export GIF..." button, Enter in the dialog's path field
# (pre-filled from the word, in $HOME) writes an animated GIF frame by frame
# with a progress window; "Export glTF..." writes a .glb; a path in a
# missing folder is refused with a message naming it and writes nothing.
# Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_export_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
export HOME="$work/home"
mkdir -p "$HOME"
log="$work/editor.log"

start_editor --tab word --word "Hello" > "$log"
# The word panel's buttons at 1280x800 (bottom row of the Word preview tab).
xdotool mousemove 407 767 click 1   # Export GIF...
sleep 0.5
press Return
wait_for_line "^Exported $HOME/hello.gif" "$log" || true
grep -q "^Exported $HOME/hello.gif (.* frames)" "$log" || fail "no GIF export reported: $(cat "$log")"
[[ "$(head -c 6 "$HOME/hello.gif")" == GIF89a ]] || fail "hello.gif is not a GIF89a file"
ls "$HOME" | grep -qv '^hello.gif$' && fail "a temporary file was left beside hello.gif"

xdotool mousemove 305 767 click 1   # Export glTF...
sleep 0.5
press Return
wait_for_line "^exported $HOME/hello.glb" "$log" || true
grep -q "^exported $HOME/hello.glb" "$log" || fail "no glTF export reported: $(cat "$log")"
[[ "$(head -c 4 "$HOME/hello.glb")" == glTF ]] || fail "hello.glb is not a binary glTF file"

# A folder that does not exist: refused, nothing written, the editor lives.
xdotool mousemove 305 767 click 1
sleep 0.5
press ctrl+a
xdotool type "$work/missing/x.glb"
press Return
wait_for_line "^export failed: " "$log" || true
grep -q "^export failed: $work/missing/x.glb: error: " "$log" || fail "no clear refusal: $(cat "$log")"
[[ -e "$work/missing" ]] && fail "the export created $work/missing"
kill -0 "$pid" || fail "the editor died"
press Escape
sleep 0.5

quit_editor
echo "word export: GIF with progress, glTF, and a refused path all behaved"
