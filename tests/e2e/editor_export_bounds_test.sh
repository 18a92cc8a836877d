#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The editor's GIF and video exports check the frame count before they
# write: a word too long for the cap is refused with a message, and no file
# is left.
# Run by ctest under xvfb-run as editor_export_bounds_test.sh EDITOR FIXTURE.
set -euo pipefail
editor="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$2" "$work/alphabet"
export XDG_CONFIG_HOME="$work/config" DACTYL_RECOVERY_DIR="$work/recovery"
# The longest holds the manifest allows: 10 s, 10 times at a word's end.
sed -i 's/"hold": [0-9.]*/"hold": 10/; s/"word_end_hold_factor": [0-9.]*/"word_end_hold_factor": 10/' \
  "$work/alphabet/alphabet.json"
word="$(printf 'a %.0s' $(seq 60))"
for file in long.gif long.mp4; do
  fail=
  if "$editor" "$work/alphabet" --size 1280x800 --word "$word" --export "$work/$file" \
       --frames 2 > "$work/out.txt" 2>&1; then
    fail=1
  fi
  grep -q "more than the 100000 frames an export may hold" "$work/out.txt" ||
    { echo "FAIL: $file: no message: $(cat "$work/out.txt")"; exit 1; }
  [[ -z "${fail:-}" ]] || { echo "FAIL: the export of a too long word to $file exited 0"; exit 1; }
  [[ ! -e "$work/$file" ]] || { echo "FAIL: $file was left"; exit 1; }
  ls "$work" | grep -q tmp && { echo "FAIL: a temporary file was left"; exit 1; }
done
echo "editor export bounds test: 2 passed, 0 failed"
