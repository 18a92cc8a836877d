#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Crash-safe saving, proven by killing the saver at every point: strace's
# fault injection sends SIGKILL at the 1st, 2nd, ... write(), fsync() and
# rename() of a whole-alphabet save (old version on disk, new one being
# saved). After each kill every file must be complete: byte for byte the old
# version or the new one, never truncated or mixed; the alphabet still loads.
#   crash_save_test.sh SAVE_HELPER FIXTURE
set -euo pipefail
helper="$1"
fixture="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Two versions: the fixture as saved, and one where every file differs.
"$helper" "$fixture" "$work/old"
cp -r "$work/old" "$work/edited"
sed -i 's/"name": "[^"]*"/"name": "Edited while saving"/' "$work/edited/alphabet.json"
for f in "$work"/edited/*.xml; do
  sed -i 's|<wrist_x>[^<]*</wrist_x>|<wrist_x>7.5</wrist_x>|' "$f"
done
sed -i 's|</release-table>|  <skip from="C" to="O"/>\n</release-table>|' "$work/edited/release.xml"
"$helper" "$work/edited" "$work/new"
files=$(cd "$work/old" && ls)
for f in $files; do
  cmp -s "$work/old/$f" "$work/new/$f" && fail "$f is the same in both versions"
done

check() {  # check WHAT: every file in $work/dst is whole old or whole new
  for f in $files; do
    if ! cmp -s "$work/dst/$f" "$work/old/$f" && ! cmp -s "$work/dst/$f" "$work/new/$f"; then
      fail "$1: $f is neither the old nor the new version ($(stat -c %s "$work/dst/$f") bytes)"
    fi
  done
  "$helper" "$work/dst" "$work/reload" >/dev/null 2>&1 || fail "$1: the alphabet no longer loads"
  rm -rf "$work/reload"
}

kills=0
for call in write fsync rename; do
  for n in $(seq 1 40); do
    rm -rf "$work/dst" && cp -r "$work/old" "$work/dst"
    # Under strace (ptrace) LeakSanitizer cannot look for leaks at the
    # exit: in the sanitizer build the helper runs without it here.
    if ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" \
         strace -f -o /dev/null -e trace="$call" -e inject="$call":signal=KILL:when="$n" \
         "$helper" "$work/new" "$work/dst" 2>/dev/null; then
      break  # Fewer than n such calls: the save finished.
    fi
    kills=$((kills + 1))
    check "killed at $call #$n"
  done
done
((kills >= 20)) || fail "only $kills kill points"
echo "crash-safe save: killed at $kills points (every write, fsync and rename); every file whole"
