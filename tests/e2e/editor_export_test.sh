#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Exporting the word preview through real input (xdotool under Xvfb): the
# word panel's "Export GIF..." button, Enter in the dialog's path field
# (pre-filled from the word, in $HOME) writes an animated GIF frame by frame
# with a progress window; "Export video..." with WebM, 240 px, 30 fps and the
# letter strip chosen by clicks writes that video (checked with ffprobe), a
# long one cancelled from its progress window leaves nothing, and a video
# named .avi is refused; "Export glTF..." writes a .glb; a path in a missing
# folder is refused with a message naming it and writes nothing.
# Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_export_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
export HOME="$work/home"
mkdir -p "$HOME"
log="$work/editor.log"

start_editor --tab word --word "Hello" > "$log"
# The word panel's buttons at 1280x800 (bottom row of the Word preview tab).
xdotool mousemove 407 767 click 1   # Export GIF...
settle
press Return
wait_for_line "^Exported $HOME/hello.gif" "$log" || true
grep -q "^Exported $HOME/hello.gif (.* frames)" "$log" || fail "no GIF export reported: $(cat "$log")"
[[ "$(head -c 6 "$HOME/hello.gif")" == GIF89a ]] || fail "hello.gif is not a GIF89a file"
ls "$HOME" | grep -qv '^hello.gif$' && fail "a temporary file was left beside hello.gif"

# Export video...: WebM, 240 px, 30 fps, the strip, then the Export button.
xdotool mousemove 520 773 click 1
settle
xdotool mousemove 540 399 click 1   # WebM (VP9): the path becomes hello.webm
settle
xdotool mousemove 400 451 click 1   # 240 px
settle
xdotool mousemove 480 477 click 1   # 30 fps
settle
xdotool mousemove 400 503 click 1   # Letter strip
settle
xdotool mousemove 416 529 click 1   # Export
wait_for_line "^Exported $HOME/hello.webm" "$log" || true
frames="$(sed -n "s|^Exported $HOME/hello.webm (\([0-9]*\) frames)|\1|p" "$log")"
[[ -n "$frames" ]] || fail "no video export reported: $(cat "$log")"
probe() {
  ffprobe -v error -count_frames -select_streams v:0 -show_entries "$1" -of csv=p=0 \
    "$HOME/hello.webm" | head -1 | tr -d ',[:space:]'
}
[[ "$(probe stream=codec_name)" == vp9 ]] || fail "hello.webm is not VP9: $(probe stream=codec_name)"
[[ "$(probe stream=width)x$(probe stream=height)" == 240x240 ]] || fail "hello.webm is not 240x240"
[[ "$(probe stream=r_frame_rate)" == 30/1 ]] || fail "hello.webm is not 30 fps"
[[ "$(probe stream=nb_read_frames)" == "$frames" ]] || fail "hello.webm: not $frames frames"
# The strip: the top rows of a frame are the light band.
ffmpeg -v error -y -i "$HOME/hello.webm" -vf "select=eq(n\,5),crop=240:12:0:0" -frames:v 1 \
  -f rawvideo -pix_fmt gray "$work/band.raw"
light="$(od -An -v -tu1 "$work/band.raw" | tr -s ' ' '\n' | awk '$1 > 200 { n++ } END { print n + 0 }')"
((light > 240 * 12 / 2)) || fail "hello.webm has no letter strip ($light light pixels in its top rows)"
ls "$HOME" | grep -q '\.tmp\.' && fail "a temporary file was left beside hello.webm"

# A video named .avi: refused in the dialog, nothing written.
xdotool mousemove 520 773 click 1
settle
press ctrl+a
press ctrl+a
xdotool type --delay 60 "$HOME/clip.avi"
press Return
wait_for_line "^export failed: $HOME/clip.avi" "$log" || true
grep -q "^export failed: $HOME/clip.avi: error: the file name must end in .mp4 (H.264) or .webm" \
  "$log" || fail "no refusal of clip.avi: $(cat "$log")"
[[ -e "$HOME/clip.avi" ]] && fail "clip.avi was written"
press Escape
settle  # The dialog is gone before the next button is clicked.

xdotool mousemove 305 767 click 1   # Export glTF...
settle
press Return
wait_for_line "^exported $HOME/hello.glb" "$log" || true
grep -q "^exported $HOME/hello.glb" "$log" || fail "no glTF export reported: $(cat "$log")"
[[ "$(head -c 4 "$HOME/hello.glb")" == glTF ]] || fail "hello.glb is not a binary glTF file"

# A folder that does not exist: refused, nothing written, the editor lives.
xdotool mousemove 305 767 click 1
settle
press ctrl+a
press ctrl+a
xdotool type "$work/missing/x.glb"
press Return
wait_for_line "^export failed: $work/missing/x.glb" "$log" || true
grep -q "^export failed: $work/missing/x.glb: error: " "$log" || fail "no clear refusal: $(cat "$log")"
[[ -e "$work/missing" ]] && fail "the export created $work/missing"
kill -0 "$pid" || fail "the editor died"
press Escape
settle

# A long word's video, cancelled from its progress window: nothing is left.
xdotool mousemove 420 625 click 1
settle
press ctrl+a
press ctrl+a
xdotool type --delay 60 "hello ache bell coach hole abba"
settle
xdotool mousemove 520 773 click 1   # Export video...
settle
press ctrl+a
press ctrl+a
xdotool type --delay 60 "$HOME/long.mp4"
press Return
settle
xdotool mousemove 320 121 click 1   # Cancel export (the progress window)
wait_for_line "^Video export cancelled" "$log" || fail "the long video was not cancelled: $(cat "$log")"
settle
ls "$HOME" | grep -q 'long' && fail "the cancelled video left $(ls "$HOME")"

quit_editor
echo "word export: GIF with progress, a chosen video, a cancelled one, glTF, and refused paths all behaved"
