#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Without a display, each program says so with the window system's reason
# and exits with status 1 (no crash, no hang). Run by ctest as
#   no_display_test.sh PROGRAM ARGS...
set -uo pipefail
out="$(env -u DISPLAY -u WAYLAND_DISPLAY timeout 20 "$@" 2>&1)"
rc=$?
echo "$out"
[[ $rc -eq 1 ]] || { echo "FAIL: exit status $rc, not 1"; exit 1; }
[[ "$out" == *"cannot open a window: no display ("*")"* ]] ||
  { echo "FAIL: the message does not say why there is no window"; exit 1; }
echo "no display: passed"
