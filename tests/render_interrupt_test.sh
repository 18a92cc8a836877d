#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SIGTERM or Ctrl+C (SIGINT) during dactyl render --gif or --video stops it
# between frames: the temporary file beside the target is removed, the
# target is never created, and the status is 143 or 130. Without this the
# temporary file stayed behind, as big as the render had grown it.
#   render_interrupt_test.sh DACTYL
set -euo pipefail
set -m  # Background jobs get their own process group and keep SIGINT.
dactyl="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
text="$(printf 'fingerspelling takes a while %.0s' {1..12})"
for output in "--gif long.gif" "--video long.mp4" "--video long.webm"; do
 read -r flag file <<<"$output"
 for signal in TERM INT; do
  expected=$((128 + $(kill -l "$signal")))
  "$dactyl" render international --text "$text" "$flag" "$work/$file" --size 64x64 \
    --fps 60 >"$work/log" 2>&1 &
  pid=$!
  # Until the temporary file exists and frames are being added to it (the
  # progress shows after a second).
  for _ in $(seq 600); do
    temp="$(ls "$work/$file".tmp.* 2>/dev/null || true)"
    [[ -n "$temp" ]] && grep -q "rendering frame" "$work/log" && break
    kill -0 "$pid" 2>/dev/null || fail "$signal: the render ended first: $(cat "$work/log")"
    sleep 0.05
  done
  [[ -n "$temp" ]] || fail "$signal: no temporary $file appeared"
  kill -"$signal" "$pid"
  set +e
  wait "$pid"
  rc=$?
  set -e
  [[ $rc == "$expected" ]] || fail "SIG$signal: status $rc, not $expected: $(cat "$work/log")"
  leftovers="$(ls "$work" | grep -v -x log || true)"
  [[ -z "$leftovers" ]] || fail "SIG$signal left $leftovers behind"
  grep -q "dactyl: interrupted" "$work/log" || fail "SIG$signal: no message: $(cat "$work/log")"
  echo "$flag $file: SIG$signal: status $rc, nothing left"
 done
done
echo "render --gif and --video: SIGTERM and SIGINT remove the unfinished file"
