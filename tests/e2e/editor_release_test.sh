#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The release-table grid through real input (xdotool under Xvfb): a click
# on the cell B -> C only selects it (the table stays as it was: a click
# used to toggle it); a double click toggles it and Ctrl+S writes it to
# release.xml (which still validates); Ctrl+Z and Ctrl+S take it back; the arrow keys move to
# B -> CH and Space toggles that one, then makes it partial (saved as a
# valid <partial>, undone with Ctrl+Z) and back to the whole release; no
# gesture file is rewritten. Run by
# ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_release_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
table="$work/alphabet/release.xml"
skips() { grep -c '<skip ' "$table" || true; }
has() { grep -q "<skip from=\"$1\" to=\"$2\"/>" "$table"; }

before_a="$(stat -c %Y.%i "$work/alphabet/A.xml")"
count="$(skips)"
has B C && fail "the fixture already skips B -> C"
start_editor --tab release
sleep 0.5
# The fixture's 10 x 10 grid at 1280x800: 22 px cells, row A at y = 170,
# column A at x = 926 (rows from, columns to).
# Clicks held across a frame; the double click's two presses 0.27 s apart (it takes 0.5).
xdotool mousemove 970 192 sleep 0.2 mousedown 1 sleep 0.1 mouseup 1
settle
save
has B C && fail "a single click on B -> C toggled it"
[[ "$(skips)" == "$count" ]] || fail "a single click changed the table"
xdotool mousedown 1 sleep 0.12 mouseup 1 sleep 0.15 mousedown 1 sleep 0.12 mouseup 1
settle
save
has B C || fail "a double click on B -> C and Ctrl+S did not skip the release in release.xml"
[[ "$(skips)" == "$((count + 1))" ]] || fail "more than one cell changed"
xmllint --noout --dtdvalid "$(dirname "$dtd")/release-table.dtd" "$table" \
  || fail "the saved table does not validate"
xdotool key ctrl+z
settle
save
has B C && fail "Ctrl+Z and Ctrl+S did not take the toggle back"
[[ "$(skips)" == "$count" ]] || fail "undo left $(skips) skips, not $count"
# Keyboard: the selection is still B -> C; Right moves to B -> CH.
press Right
sleep 0.2
press space
settle
save
has B CH || fail "Right then Space did not toggle B -> CH"
# Space again: the third kind, a partial release, saved as <partial> (with
# its chains) and still valid; Ctrl+Z takes it back to the skip.
press space
settle
save
grep -q '<partial from="B" to="CH" chains="[a-z ]*" via="[0-9.]*" at="[0-9.]*"' "$table" \
  || fail "a second Space on B -> CH did not make it partial in release.xml"
has B CH && fail "B -> CH is both skipped and partial"
xmllint --noout --dtdvalid "$(dirname "$dtd")/release-table.dtd" "$table" \
  || fail "the table with a partial entry does not validate"
xdotool key ctrl+z
settle
save
has B CH || fail "Ctrl+Z did not take the partial release back to the skip"
grep -q '<partial ' "$table" && fail "Ctrl+Z left a partial entry"
# Space twice more: partial, then the whole release (the cell leaves the file).
press space
settle
press space
settle
save
has B CH && fail "Space from partial did not play the whole release"
grep -q 'to="CH"' "$table" && grep -q 'from="B" to="CH"' "$table" && fail "B -> CH is still listed"
[[ "$(stat -c %Y.%i "$work/alphabet/A.xml")" == "$before_a" ]] || fail "a gesture file was rewritten"
quit_editor
echo "release grid: click to look, double click, undo, keyboard toggle, the partial kind and save all reached release.xml"
