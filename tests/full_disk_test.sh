#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every export onto a full disk: a small tmpfs (in a private mount
# namespace, so nothing shows outside the test) with a few kilobytes free.
# Each export must fail with a message naming its file and saying the disk
# is full, leave nothing under the target's name and no temporary file
# beside it, and leave an older file of that name as it was.
#   full_disk_test.sh DACTYL
set -euo pipefail
dactyl="$1"
fail() { echo "FAIL: $*"; exit 1; }

if [[ "${DACTYL_FULL_DISK_INSIDE:-}" != 1 ]]; then
  # Root may mount in a new mount namespace; anyone else in a user namespace.
  for how in "unshare --mount" "unshare --user --map-root-user --mount"; do
    if $how true 2>/dev/null; then
      exec env DACTYL_FULL_DISK_INSIDE=1 $how bash "$0" "$@"
    fi
  done
  echo "full_disk_test: cannot make a mount namespace here (unshare refused); not run" >&2
  exit 77
fi

disk="$(mktemp -d)"
trap 'umount "$disk" 2>/dev/null || true; rm -rf "$disk"' EXIT
mount -t tmpfs -o size=1m tmpfs "$disk" || fail "cannot mount a tmpfs on $disk"
text="Hello world"

# fill: leave about 12 KB free.
fill() {
  rm -f "$disk/filler"
  local free
  free=$(( $(stat -f -c '%a * %S' "$disk") ))
  head -c $(( free - 12 * 1024 )) /dev/zero >"$disk/filler"
}

# expect NAME COMMAND...: COMMAND writes $disk/NAME and must fail cleanly.
expect() {
  local name="$1"
  shift
  fill
  printf 'an older file\n' >"$disk/$name"
  set +e
  "$@" >"$disk/../log.$$" 2>&1
  local status=$?
  set -e
  local log
  log="$(cat "$disk/../log.$$")"
  rm -f "$disk/../log.$$"
  ((status != 0)) || fail "$name: status 0 on a full disk: $log"
  grep -q "No space left on device" <<<"$log" || fail "$name: does not say the disk is full: $log"
  grep -q "$disk/$name" <<<"$log" || fail "$name: the message does not name the file: $log"
  [[ "$(cat "$disk/$name")" == "an older file" ]] || fail "$name: the older file was replaced"
  local left
  left="$(ls -A "$disk" | grep -v -x -e filler -e "$name" || true)"
  [[ -z "$left" ]] || fail "$name: left behind: $left"
  echo "$name: status $status: $(grep -m1 "No space" <<<"$log")"
  rm -f "$disk/$name"
}

expect hello.mp4 "$dactyl" render international "$text" --video "$disk/hello.mp4"
expect hello.webm "$dactyl" render international "$text" --video "$disk/hello.webm"
expect hello.gif "$dactyl" render international "$text" --gif "$disk/hello.gif" --size 240x240
expect hello.png "$dactyl" render international "$text" --out "$disk/hello.png"
expect hello.glb "$dactyl" export international "$text" --out "$disk/hello.glb"
expect hello.bvh "$dactyl" export international "$text" --out "$disk/hello.bvh"
expect alphabet.glb "$dactyl" export international --alphabet --out "$disk/alphabet.glb"
echo "full disk: every export failed cleanly"
