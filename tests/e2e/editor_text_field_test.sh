#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Ctrl+Z in a text field is the field's (xdotool under Xvfb): after a
# slider edit, typing in the word preview's field and pressing Ctrl+Z
# leaves the document's edit alone (it used to undo it); once the field is
# left (Esc), Ctrl+Z undoes the edit. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_text_field_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
title() { xdotool getwindowname "$(xdotool search --name "Dactyl editor" | head -1)"; }
wait_title() {  # wait_title PATTERN MESSAGE: until the title matches (10 s)
  for _ in $(seq 50); do [[ "$(title)" == $1 ]] && return 0; sleep 0.2; done
  fail "$2: the title is '$(title)'"
}
start_editor
xdotool mousemove 990 100 mousedown 1 mousemove 1010 100 sleep 0.2 mousemove 1040 100 \
        sleep 0.2 mouseup 1
wait_title "* \*" "the slider drag did not edit A"
# The Word preview tab, then the word field (each click taken before the next).
click 424 598  # The Word preview tab
click 380 625  # The word field
xdotool type --delay 40 "ab"
settle
[[ -n "${SHOT:-}" ]] && import -window root "$SHOT.png"
press ctrl+z
sleep 1.5
[[ "$(title)" == *" *" ]] || fail "Ctrl+Z in the text field undid the slider edit: $(title)"
press Escape
sleep 1.5  # The field lets go of the keyboard a frame later; frames are slow under ASan.
[[ -n "${SHOT:-}" ]] && import -window root "$SHOT.2.png"
press ctrl+z
wait_title "*[^*]" "Ctrl+Z outside the text field did not undo the slider edit"
echo "editor text field test: 1 passed, 0 failed"
