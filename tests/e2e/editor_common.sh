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

# select_all: Ctrl+A as a hurried hand types it, Ctrl let go before A:
# Ctrl down in one frame, then A down, Ctrl up and A up at once (as X gave
# xdotool's ctrl+a in a slow frame, when it came out as a plain A).
select_all() {
  xdotool keydown ctrl
  frames 1
  xdotool keydown --delay 0 a keyup --delay 0 ctrl keyup --delay 0 a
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

# The editor's frame beacon (app/src/window/frame_beacon.h): the frame
# whose input it last took, and how many events still wait.
export DACTYL_FRAME_FILE="$work/frame"
frame_beacon() {
  local line
  line="$(cat "$DACTYL_FRAME_FILE" 2>/dev/null || true)"
  echo "${line:-0 0}"
}

# settle: until the editor has taken every event sent to it so far and
# drawn three frames since (a button acts on the frame that takes its
# release, a popup opens on the next, its field has the keyboard on the one
# after): at most 30 s. Use it instead of a sleep between a click or key
# and what depends on it.
settle() {
  local frame waiting start taken=0
  read -r start waiting < <(frame_beacon)
  for _ in $(seq 300); do
    if [[ -n "${pid:-}" ]] && ! kill -0 "$pid" 2>/dev/null; then
      fail "settle: the editor is gone"
    fi
    read -r frame waiting < <(frame_beacon)
    ((frame < start)) && start=0  # Another editor started since.
    if ((taken == 0 && frame >= start + 2 && waiting == 0)); then
      taken="$frame"
    fi
    ((taken > 0 && frame >= taken + 3)) && return 0
    sleep 0.1
  done
  fail "settle: the editor took no input for 30 s (frame $frame, $waiting events waiting)"
}

# frames N: until the editor has drawn N more frames (at most 30 s).
frames() {
  local start frame
  read -r start _ < <(frame_beacon)
  for _ in $(seq 300); do
    read -r frame _ < <(frame_beacon)
    ((frame < start)) && start=0
    ((frame >= start + $1)) && return 0
    sleep 0.05
  done
  fail "frames: the editor drew no frame for 30 s"
}

# hover X Y: the pointer moved to (X, Y) and two frames drawn with it there
# (ImGui hovers an item a frame after the pointer came: a menu opens its
# submenu, and a tab or a button that overlaps others takes a click only
# when it was hovered on the frame before). click X Y: hover, a click,
# then settle.
hover() {
  xdotool mousemove "$1" "$2"
  frames 2
}
click() {
  hover "$1" "$2"
  xdotool click 1
  settle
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

# start_editor [OPTIONS...]: opens the scratch alphabet at 1280x800,
# without multisampling (--samples 0: a frame draws two to three times
# faster on llvmpipe, and these tests wait for frames; the smoke tests and
# the screenshots in the docs have the default 8 samples).
start_editor() {
  rm -f "$DACTYL_FRAME_FILE"
  "$editor" "$work/alphabet" --size 1280x800 --samples 0 "$@" &
  pid=$!
  for _ in $(seq 100); do
    xdotool search --name "Dactyl editor" >/dev/null 2>&1 && break
    sleep 0.1
  done
  # Its first frames lay the panels out: a click before them meets nothing.
  settle
  sleep 0.2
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
  click "$1" "$2"
  click 116 109  # Delete
  click 150 148  # The popup's Delete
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
