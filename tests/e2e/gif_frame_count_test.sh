#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One frame-count rule for every export: the editor's GIF of a word has as
# many frames as `dactyl render --gif` of the same word at the same fps
# (the editor took floor(duration x fps) + 1, the CLI ceil(...) + 1), and
# its video as many as `dactyl render --video` (one fewer). Run by ctest
# under xvfb-run as gif_frame_count_test.sh DACTYL EDITOR FIXTURE.
set -euo pipefail
dactyl="$1"
editor="$2"
fixture="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export XDG_CONFIG_HOME="$work/config" DACTYL_RECOVERY_DIR="$work/recovery"
fail() { echo "FAIL: $*"; exit 1; }
for word in Hello Bach Echo; do
 kinds=gif
 [[ $word == Hello ]] && kinds="gif mp4"  # The video's rule once: each run is 400 frames.
 for kind in $kinds; do
  flag=--gif
  [[ $kind == mp4 ]] && flag=--video
  # The rule does not depend on the hand drawn: the light segments keep
  # 400 editor frames short on a machine without a GPU.
  cli="$("$dactyl" render "$fixture" --text "$word" "$flag" "$work/cli.$kind" --fps 25 \
    --size 16x16 --mesh segments)"
  cli_frames="$(sed -n 's/^wrote .*, \([0-9]*\) frames at 25 fps.*/\1/p' <<<"$cli")"
  ed="$("$editor" "$fixture" --size 1280x800 --word "$word" --export "$work/ed.$kind" --frames 400 \
    --mesh segments)"
  ed_frames="$(sed -n 's/^Exported .* (\([0-9]*\) frames)$/\1/p' <<<"$ed" | head -1)"
  [[ -n "$cli_frames" && "$cli_frames" == "$ed_frames" ]] ||
    fail "$word.$kind: the CLI wrote $cli_frames frames, the editor ${ed_frames:-none}: $cli $ed"
  echo "$word.$kind: $cli_frames frames from both"
 done
done
echo "GIF and video frame counts: 1 passed, 0 failed"
