# SPDX-License-Identifier: MIT
# Sourced by the editor's real-input tests: arguments, a scratch copy of the
# fixture alphabet with its own config and recovery folders, tapping keys,
# and starting the editor and waiting for its window.
set -euo pipefail
editor="$1"
fixture="$2"
dtd="$3"
work="$(mktemp -d)"
trap 'if [[ -n "${pid:-}" ]]; then kill -9 "$pid" 2>/dev/null || true; fi; rm -rf "$work"' EXIT
cp -r "$fixture" "$work/alphabet"
export XDG_CONFIG_HOME="$work/config" DACTYL_RECOVERY_DIR="$work/recovery"
fail() { echo "FAIL: $*"; exit 1; }
# press KEY...: each key tapped as xdotool types (down and up 12 ms apart,
# shorter than a frame: the programs' input queue must hold it for ImGui).
press() {
  for k in "$@"; do
    xdotool key "$k"
    sleep 0.05
  done
}

# wait_for_line PATTERN FILE: until a line of FILE matches PATTERN (grep -E),
# at most 20 s; false if none did.
wait_for_line() {
  for _ in $(seq 100); do
    grep -qE "$1" "$2" && return 0
    sleep 0.2
  done
  return 1
}

# save: Ctrl+S, then until the window's title no longer marks unsaved
# changes (at most 10 s). On a slow frame the edit just made may not have
# reached the title yet, and the title would read as saved before the save:
# first it waits (at most 2 s) for the title to mark the edit.
save() {
  local window
  window="$(xdotool search --name "Dactyl editor" | head -1)"
  for _ in $(seq 10); do
    [[ "$(xdotool getwindowname "$window")" == *" *" ]] && break
    sleep 0.2
  done
  xdotool key ctrl+s
  for _ in $(seq 50); do
    [[ "$(xdotool getwindowname "$window")" != *" *" ]] && break
    sleep 0.2
  done
  sleep 0.2
}

# start_editor [OPTIONS...]: opens the scratch alphabet at 1280x800.
start_editor() {
  "$editor" "$work/alphabet" --size 1280x800 "$@" &
  pid=$!
  for _ in $(seq 100); do
    xdotool search --name "Dactyl editor" >/dev/null 2>&1 && break
    sleep 0.1
  done
  sleep 1
}

# quit_editor: Ctrl+Q with nothing unsaved must end the editor cleanly.
quit_editor() {
  xdotool key ctrl+q
  for _ in $(seq 30); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && fail "Ctrl+Q did not quit a saved document"
  wait "$pid" || fail "the editor exited with an error"
}

# delete_letter X Y: the letter at (X, Y) of the Alphabet panel, deleted
# with its Delete button and the confirmation's.
delete_letter() {
  xdotool mousemove "$1" "$2" click 1
  sleep 0.5
  xdotool mousemove 116 109 click 1  # Delete
  sleep 0.5
  xdotool mousemove 150 148 click 1  # The popup's Delete
  sleep 0.5
}

# count_pixels GEOMETRY CONDITION: of a screenshot's GEOMETRY crop, about
# how many pixels have r, g, b (0-255) meeting the awk CONDITION ("b > r +
# 25"): every second pixel each way is looked at, and the count is four
# times theirs (a quarter of the text to read for awk).
count_pixels() {
  import -window root "$work/screen.png"
  convert "$work/screen.png" -crop "$1" +repage -sample 50% -depth 8 txt:- |
    awk -F'[(),]' "NR > 1 { r = \$3; g = \$4; b = \$5; n += ($2) } END { print 4 * n }"
}
