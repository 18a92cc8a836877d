#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The editor and another program writing the same alphabet (xdotool under
# Xvfb): while A is edited, another program changes B.xml, the alphabet's
# name and a release pair; Ctrl+S writes A.xml only and keeps all three.
# Then A.xml itself changes on disk while A is edited again: Ctrl+S asks
# first (the "Changed on disk" dialog), Esc cancels it, and A.xml keeps the
# other program's version; the document stays unsaved. Run by ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_disk_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
hand_tx() { grep -m1 '<hand_tx>' "$1" | sed 's/[^0-9.-]//g'; }
drag() {
  xdotool mousemove 990 100 mousedown 1 mousemove 1010 100 sleep 0.2 \
          mousemove "$1" 100 sleep 0.2 mouseup 1
  sleep 0.5
}
title() { xdotool getwindowname "$(xdotool search --name "Dactyl editor" | head -1)"; }
a="$work/alphabet/A.xml"
b="$work/alphabet/B.xml"

start_editor
drag 1040
# Another program, meanwhile:
sed -i '0,/<hand_tx>[^<]*</s//<hand_tx>7.5</' "$b"
sed -i 's/"name": "Test fixture"/"name": "Renamed elsewhere"/' "$work/alphabet/alphabet.json"
sed -i 's|</release-table>|  <skip from="C" to="E"/>\n</release-table>|' "$work/alphabet/release.xml"
save
[[ "$(hand_tx "$a")" != 0 ]] || fail "Ctrl+S did not save the edit of A"
[[ "$(hand_tx "$b")" == 7.5 ]] || fail "Ctrl+S wrote over B.xml, which another program changed"
grep -q '"Renamed elsewhere"' "$work/alphabet/alphabet.json" ||
  fail "Ctrl+S wrote over the manifest, which another program changed"
grep -q '<skip from="C" to="E"/>' "$work/alphabet/release.xml" ||
  fail "Ctrl+S wrote over the release table, which another program changed"
[[ -n "${SHOT:-}" ]] && import -window root "$SHOT.1.png"
press Escape  # The notice of the files changed on disk.
[[ -n "${SHOT:-}" ]] && import -window root "$SHOT.2.png"

sleep 0.5
# Now A.xml itself changes on disk while A is edited here.
drag 1065
for _ in $(seq 50); do [[ "$(title)" == *" *" ]] && break; sleep 0.2; done
[[ "$(title)" == *" *" ]] || fail "the second drag did not edit A: $(title)"
sed -i '0,/<hand_tx>[^<]*</s//<hand_tx>-3.25</' "$a"
xdotool key ctrl+s
sleep 1
[[ "$(hand_tx "$a")" == -3.25 ]] || fail "Ctrl+S wrote over A.xml without asking"
[[ -n "${SHOT:-}" ]] && import -window root "$SHOT.3.png"
press Escape  # Cancel: nothing is saved.
sleep 0.3
[[ "$(hand_tx "$a")" == -3.25 ]] || fail "cancelling the dialog wrote A.xml"
[[ "$(title)" == *" *" ]] || fail "the document is no longer marked unsaved: $(title)"
echo "editor disk test: 1 passed, 0 failed"
