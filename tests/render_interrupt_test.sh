#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SIGTERM or Ctrl+C (SIGINT) during dactyl render --gif stops it between
# frames: the temporary file beside the target is removed, the target is
# never created, and the status is 143 or 130. Without this the temporary
# file stayed behind, as big as the render had grown it.
#   render_interrupt_test.sh DACTYL
set -euo pipefail
set -m  # Background jobs get their own process group and keep SIGINT.
dactyl="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
text="$(printf 'fingerspelling takes a while %.0s' {1..12})"
for signal in TERM INT; do
  expected=$((128 + $(kill -l "$signal")))
  "$dactyl" render international --text "$text" --gif "$work/long.gif" --size 64x64 \
    --fps 60 >"$work/log" 2>&1 &
  pid=$!
  # Until the temporary GIF exists and holds a few frames.
  for _ in $(seq 600); do
    temp="$(ls "$work"/long.gif.tmp.* 2>/dev/null || true)"
    [[ -n "$temp" && "$(stat -c %s "$temp")" -gt 20000 ]] && break
    kill -0 "$pid" 2>/dev/null || fail "$signal: the render ended first: $(cat "$work/log")"
    sleep 0.05
  done
  [[ -n "$temp" ]] || fail "$signal: no temporary GIF appeared"
  kill -"$signal" "$pid"
  set +e
  wait "$pid"
  rc=$?
  set -e
  [[ $rc == "$expected" ]] || fail "SIG$signal: status $rc, not $expected: $(cat "$work/log")"
  leftovers="$(ls "$work" | grep -v -x log || true)"
  [[ -z "$leftovers" ]] || fail "SIG$signal left $leftovers behind"
  grep -q "dactyl: interrupted" "$work/log" || fail "SIG$signal: no message: $(cat "$work/log")"
done
echo "render --gif: SIGTERM and SIGINT remove the unfinished GIF"
