# SPDX-License-Identifier: MIT
# Sourced by the editor's real-input tests: arguments, a scratch copy of the
# fixture alphabet with its own config and recovery folders, pressing keys
# long enough for Dear ImGui 1.86, and starting
# the editor and waiting for its window.
set -euo pipefail
editor="$1"
fixture="$2"
dtd="$3"
work="$(mktemp -d)"
trap 'if [[ -n "${pid:-}" ]]; then kill -9 "$pid" 2>/dev/null || true; fi; rm -rf "$work"' EXIT
cp -r "$fixture" "$work/alphabet"
export XDG_CONFIG_HOME="$work/config" DACTYL_RECOVERY_DIR="$work/recovery"
fail() { echo "FAIL: $*"; exit 1; }
# press KEY...: each key held 0.1 s (Dear ImGui 1.86 misses shorter ones).
press() {
  for k in "$@"; do
    xdotool keydown "$k" sleep 0.1 keyup "$k"
    sleep 0.05
  done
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
