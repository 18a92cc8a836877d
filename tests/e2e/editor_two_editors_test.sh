#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Two editors on one alphabet folder (xdotool under Xvfb): the second one
# changes B and saves; when the first one's window gets the focus back it
# says B.xml changed on disk; the first one then changes A and saves, and
# B keeps the second one's change (it used to be written back). Run by
# ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_two_editors_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
hand_tx() { grep -m1 '<hand_tx>' "$1" | sed 's/[^0-9.-]//g'; }
title_of() { xdotool getwindowname "$1"; }
wait_title() {  # wait_title WINDOW PATTERN: until its title matches (10 s)
  for _ in $(seq 50); do [[ "$(title_of "$1")" == $2 ]] && return 0; sleep 0.2; done
  fail "window $1's title is '$(title_of "$1")', not $2"
}
drag() {
  xdotool mousemove 990 100 mousedown 1 mousemove 1010 100 sleep 0.2 \
          mousemove "$1" 100 sleep 0.2 mouseup 1
  sleep 0.5
}
focus() { xdotool windowraise "$1" windowfocus --sync "$1"; sleep 0.5; }

"$editor" "$work/alphabet" --size 1280x800 --samples 0 > "$work/first.txt" &
pid=$!
for _ in $(seq 100); do xdotool search --name "Dactyl editor" >/dev/null 2>&1 && break; sleep 0.1; done
sleep 1
first="$(xdotool search --name "Dactyl editor" | head -1)"
"$editor" "$work/alphabet" --size 1280x800 --samples 0 --letter B > "$work/second.txt" &
second_pid=$!
trap 'kill -9 "$pid" "$second_pid" 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 100); do
  [[ "$(xdotool search --name "Dactyl editor" | wc -l)" == 2 ]] && break
  sleep 0.1
done
sleep 1
second="$(xdotool search --name "Dactyl editor" | grep -v -x "$first" | head -1)"
[[ -n "$second" ]] || fail "the second editor has no window"

focus "$second"
drag 1040
wait_title "$second" "* \*"
xdotool key ctrl+s
wait_title "$second" "*[^*]"
b_second="$(hand_tx "$work/alphabet/B.xml")"
[[ "$b_second" != 0 ]] || fail "the second editor did not save B"

focus "$first"
wait_for_line "^changed on disk: B.xml$" "$work/first.txt" ||
  fail "the first editor did not notice B.xml on getting the focus: $(cat "$work/first.txt")"
press Escape
sleep 0.5
drag 1065
wait_title "$first" "* \*"
xdotool key ctrl+s
wait_title "$first" "*[^*]"
[[ "$(hand_tx "$work/alphabet/A.xml")" != 0 ]] || fail "the first editor did not save A"
[[ "$(hand_tx "$work/alphabet/B.xml")" == "$b_second" ]] ||
  fail "the first editor's save wrote B back to $(hand_tx "$work/alphabet/B.xml")"
echo "two editors test: 1 passed, 0 failed"
