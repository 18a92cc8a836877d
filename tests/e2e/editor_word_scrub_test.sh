#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The word preview's strip and scrubber through real input (xdotool under
# Xvfb), read back from the screen: "hola    cho" typed and paused; a click on
# ch in the strip puts the highlight (the current letter) on ch, a click on
# the space between the words leaves it there, one on h moves it to h, and
# the scrubber dragged to its end puts it on the last O. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_word_scrub_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
click() {
  xdotool mousemove "$1" "$2" click 1
  settle
}
# highlight: the middle x of the strip's current-letter highlight (its
# colour, #FFC43C), or nothing.
highlight() {
  xdotool mousemove 700 300  # No tooltip over the strip.
  sleep 0.8
  import -window root "$work/screen.png"
  convert "$work/screen.png" -crop 330x22+260+700 +repage txt:- | grep -i "#FFC43C" |
    awk -F'[,:]' '{ x += $1; n++ } END { if (n > 20) printf "%d\n", 260 + x / n }'
}
start_editor
click 424 599  # The Word preview tab.
click 420 625  # Its text field.
# Lower case and slow: an upper-case letter takes the input queue three
# frames (Shift, the letter, Shift), and frames are slow under load.
xdotool type --delay 250 "hola    cho"
sleep 2
click 275 651  # Pause.

click 325 711  # ch.
at="$(highlight)"
[[ -n "$at" ]] && ((at > 317 && at < 333)) || fail "a click on ch put the highlight at '$at'"
click 308 711  # The spaces between the words: no letter.
between="$(highlight)"
[[ "$between" == "$at" ]] || fail "a click between the words moved the highlight from $at to $between"
click 269 711  # h.
at="$(highlight)"
[[ -n "$at" ]] && ((at < 281)) || fail "a click on h put the highlight at '$at'"

xdotool mousemove 300 676 mousedown 1
sleep 0.5
xdotool mousemove 450 676
sleep 0.5
xdotool mousemove 600 676
sleep 0.5
xdotool mouseup 1
at="$(highlight)"
[[ -n "$at" ]] && ((at > 334)) || fail "the scrubber at its end put the highlight at '$at'"
kill -0 "$pid" || fail "the editor died"
echo "editor word scrub test: 1 passed, 0 failed"
