#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# dactyl render and export estimate their output before they allocate or
# render anything, and refuse past the documented caps with a message and
# status 1, writing nothing: at most 100,000 frames for --frames and --gif
# and 100,000 samples for export (a 200 KB text is 1.7 million frames at
# 25 fps; a letter held 1e10 s once overflowed to a 1-frame GIF), and 64
# Mpixels for a contact sheet (8192x8192 cells aborted with std::bad_alloc).
# Under a 2 GB address-space limit, so that a build without the caps fails
# here instead of exhausting the machine.
#   output_caps_test.sh DACTYL FIXTURE
set -euo pipefail
dactyl="$1"
fixture="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
limit=2000000
[[ "$(nm "$dactyl" 2>/dev/null | grep -c __asan_init || true)" != 0 ]] && limit=unlimited

# STATUS PATTERN ARGS...: dactyl ARGS must end with STATUS and a message
# matching PATTERN, within a minute.
expect() {
  local status="$1" pattern="$2"
  shift 2
  set +e
  out="$(ulimit -v "$limit"; timeout 60 "$dactyl" "$@" 2>&1)"
  local rc=$?
  set -e
  [[ $rc == "$status" ]] || fail "dactyl $*: status $rc, not $status: ${out:0:2000}"
  grep -qE -- "$pattern" <<<"$out" || fail "dactyl $*: no message matching '$pattern': $out"
}

# A letter held 1e10 s (hold 1e5 s times a word-end factor of 1e5) can no
# longer be written: the manifest bounds both (10 s, 10x).
cp -r "$fixture" "$work/slow"
sed -i 's/"hold": 0.14,/"hold": 100000,/; s/"word_end_hold_factor": 1.75,/"word_end_hold_factor": 100000,/' \
  "$work/slow/alphabet.json"
grep -q '"word_end_hold_factor": 100000,' "$work/slow/alphabet.json" || fail "fixture not slowed"
expect 1 "alphabet.json:[0-9]+: error: timing: 'hold' must be a number from 0 to 10" \
  check "$work/slow"
# The longest holds it allows, over 60 one-letter words: about 6,000 s.
sed -i 's/"hold": 100000,/"hold": 10,/; s/"word_end_hold_factor": 100000,/"word_end_hold_factor": 10,/' \
  "$work/slow/alphabet.json"
words="$(printf 'A %.0s' $(seq 60))"
mkdir "$work/frames"
expect 1 "^dactyl: --gif: the text takes [0-9.]+ s: [0-9]+ frames at 25 fps; the limit is 100000" \
  render "$work/slow" --text "$words" --gif "$work/slow.gif" --size 16x16
expect 1 "^dactyl: --frames: the text takes .* frames at 120 fps; the limit is 100000" \
  render "$work/slow" --text "$words" --frames "$work/frames" --fps 120 --size 16x16
expect 1 "^dactyl: --out: the text takes .* samples at 60 fps; the limit is 100000" \
  export "$work/slow" --text "$words" --out "$work/slow.glb"

# 200 KB of ordinary text.
yes 'the quick brown fox jumps over the lazy dog' | head -c 200000 > "$work/big.txt" || true  # yes ends on SIGPIPE
expect 1 "^dactyl: --gif: the text takes [0-9.]+ s: [0-9]+ frames at 25 fps; the limit is 100000" \
  render international --file "$work/big.txt" --gif "$work/big.gif" --size 16x16
expect 1 "^dactyl: --out: the text takes [0-9.]+ s: [0-9]+ samples at 240 fps; the limit is 100000" \
  export international --file "$work/big.txt" --fps 240 --out "$work/big.glb"

expect 1 "^dactyl: --contact-sheet: 57376x34426 pixels for 26 letters in cells of 8192 pixels; the limit is 64 Mpixels" \
  render international --contact-sheet "$work/sheet.png" --size 8192x8192

leftovers="$(ls -A "$work" | grep -v -x -e slow -e frames -e big.txt || true)"
[[ -z "$leftovers" && -z "$(ls -A "$work/frames")" ]] || fail "refused outputs were written: $leftovers"
# Under the caps all is as before.
expect 0 "wrote .*ok.gif \(GIF, 16x16, 3 frames" render "$fixture" --text A --gif "$work/ok.gif" --size 16x16 --fps 5
echo "output caps: refused before rendering, with the estimate and the limit"
