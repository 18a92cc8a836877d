#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The editor through real input (xdotool under Xvfb): a slider drag, Ctrl+S,
# Ctrl+Z and Ctrl+S, Ctrl+Y and Ctrl+S (the file on disk follows and still
# validates against the DTD, an unchanged file is left alone), Ctrl+Q; a
# second run shows the saved value; then unsaved work: Ctrl+Q waits for an
# answer and after kill -9 the recovery folder holds the work while the
# user's file is untouched. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_edit_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
export DACTYL_AUTOSAVE_SECONDS=1
hand_tx() { grep -m1 '<hand_tx>' "$1" | sed 's/[^0-9.-]//g'; }
start() { start_editor; }
# Drags the first slider of the phase panel (hand_tx, range -30..30 cm)
# from its middle to x = $1.
drag() {
  xdotool mousemove 990 100 mousedown 1 mousemove 1010 100 sleep 0.2 \
          mousemove "$1" 100 sleep 0.2 mouseup 1
  settle
}

before_b="$(stat -c %Y.%i "$work/alphabet/B.xml")"
start
drag 1040
save
[[ "$(hand_tx "$work/alphabet/A.xml")" != 0 ]] || fail "Ctrl+S did not save the dragged value"
xdotool key ctrl+z
settle
save
[[ "$(hand_tx "$work/alphabet/A.xml")" == 0 ]] || fail "Ctrl+Z then Ctrl+S did not restore the value"
[[ "$(stat -c %Y.%i "$work/alphabet/B.xml")" == "$before_b" ]] || fail "an unchanged file was rewritten"
xdotool key ctrl+y
settle
save
saved="$(hand_tx "$work/alphabet/A.xml")"
[[ "$saved" != 0 ]] || fail "Ctrl+Y then Ctrl+S did not bring the value back"
xmllint --noout --dtdvalid "$dtd" "$work/alphabet/A.xml" || fail "the saved file does not validate"
quit_editor  # Nothing unsaved: quits at once.

# A second run opens the file again and shows the saved value.
shown="$("$editor" "$work/alphabet" --letter A --frames 3 --print-phase | grep '^A phase')" ||
  fail "the second run printed no phase of A"
[[ "$shown" == *" hand_tx=$saved "* ]] || fail "the second run shows '$shown', not hand_tx=$saved"

start

# Unsaved work: Ctrl+Q must not quit without an answer...
drag 1065
xdotool key ctrl+q
settle
kill -0 "$pid" 2>/dev/null || fail "the editor quit with unsaved changes without asking"
# ...and after kill -9 the autosave holds it, the user's file untouched.
sleep 1.5
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
recovered="$(find "$work/recovery" -name A.xml | head -1)"
[[ -n "$recovered" ]] || fail "no recovery file after kill -9"
[[ "$(hand_tx "$recovered")" != "$saved" ]] || fail "the recovery file lacks the unsaved edit"
[[ "$(hand_tx "$work/alphabet/A.xml")" == "$saved" ]] || fail "the user's file changed without saving"
echo "editor edit test: 1 passed, 0 failed"
