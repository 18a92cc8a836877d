#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Memory running out ends dactyl with one clear line and status 1, never
# "terminate called after throwing an instance of 'std::bad_alloc'" and an
# abort: a 256 KB text (its timeline takes hundreds of MB) spelled in 300 MB
# of address space, where a short one still works (the shared libraries
# alone, FFmpeg's for the video export among them, map about 150 MB). Skipped (77) in an
# AddressSanitizer build, whose shadow memory alone needs terabytes of
# address space.
#   out_of_memory_test.sh DACTYL
set -euo pipefail
dactyl="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
if [[ "$(nm "$dactyl" 2>/dev/null | grep -c __asan_init || true)" != 0 ]]; then
  echo "skipped: an AddressSanitizer build cannot run under an address-space limit"
  exit 77
fi
limit=300000
yes 'the quick brown fox jumps over the lazy dog' | head -c 260000 > "$work/big.txt" || true
for command in spell export; do
  extra=()
  [[ "$command" == export ]] && extra=(--out "$work/out.glb")
  out="$(ulimit -v "$limit"; "$dactyl" "$command" international A "${extra[@]}" 2>&1)" ||
    fail "$command: a short text fails in $limit KB, the test cannot tell: $out"
  rm -f "$work/out.glb"
  set +e
  out="$(ulimit -v "$limit"; "$dactyl" "$command" international --file "$work/big.txt" \
         "${extra[@]}" 2>&1)"
  rc=$?
  set -e
  [[ $rc == 1 ]] || fail "$command: status $rc, not 1: ${out:0:500}"
  [[ "$out" == "dactyl: out of memory: the input needs more than the memory available" ]] ||
    fail "$command: not one clear line: ${out:0:500}"
  [[ ! -e "$work/out.glb" ]] || fail "$command: wrote an output"
done
echo "out of memory: one line and status 1"
