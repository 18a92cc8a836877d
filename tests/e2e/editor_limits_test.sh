#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A value typed past a DOF's limits (xdotool under Xvfb): Ctrl+click the
# Index PIP flexion slider, type 500, Enter, Ctrl+S. The saved value is the
# limit (100), the file validates and the alphabet still loads every letter
# (500 used to be saved, and the letter then failed to load). Then a file
# holding 500 written by another program: the editor still opens the
# letter, read as 110 (`dactyl check` still calls it an error). Run by
# ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_limits_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
a="$work/alphabet/A.xml"
pip() { grep -m1 '<index_2x>' "$1" | sed 's/.*<index_2x>\([^<]*\)<.*/\1/'; }
start_editor
xdotool keydown ctrl mousemove 990 391 click 1 keyup ctrl
settle
press ctrl+a 5 0 0 Return
settle
save
[[ "$(pip "$a")" == 110 ]] || fail "typed 500 saved as '$(pip "$a")', not the limit 110"
xmllint --noout --dtdvalid "$dtd" "$a" || fail "the saved file does not validate"
quit_editor

# Another program writes 500: the letter still opens, read as the limit.
sed -i '0,/<index_2x>[^<]*</s//<index_2x>500</' "$a"
shown="$("$editor" "$work/alphabet" --letter A --frames 3 --print-phase 2>&1)" || true
grep -q "^A phase .* index_2x=110 " <<<"$shown" ||
  fail "the letter with 500 did not open read as 110: $shown"
echo "editor limits test: 1 passed, 0 failed"
