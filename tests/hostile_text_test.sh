#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A 100 MB text file for dactyl spell (and export): refused at once with a
# message naming the file and the limit, in bounded memory (1 GB address
# space), never a crash. Invalid UTF-8 is reported, not spelled.
#   hostile_text_test.sh DACTYL
set -euo pipefail
dactyl="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
head -c 100000000 /dev/zero | tr '\0' 'a' > "$work/big.txt"
# 1 GB of address space, except for an AddressSanitizer build (its shadow
# memory alone reserves terabytes of address space).
limit=1000000
[[ "$(nm "$dactyl" 2>/dev/null | grep -c __asan_init || true)" != 0 ]] && limit=unlimited
for command in spell export; do
  extra=()
  [[ "$command" == export ]] && extra=(--out "$work/big.glb")
  set +e
  out="$(ulimit -v "$limit"; "$dactyl" "$command" international --file "$work/big.txt" "${extra[@]}" 2>&1)"
  rc=$?
  set -e
  [[ $rc == 1 ]] || fail "$command: exit status $rc, not 1 (a refusal): $out"
  [[ "$out" == "$work/big.txt: error: file too large (100000000 bytes; the limit is 262144)" ]] ||
    fail "$command: unclear message: $out"
done
[[ ! -e "$work/big.glb" ]] || fail "export wrote a file for a refused text"
printf 'AB\xff\xfeC' > "$work/bad.txt"
out="$("$dactyl" spell international --file "$work/bad.txt")"
grep -q "skipped .* at byte 2: invalid UTF-8" <<<"$out" || fail "invalid UTF-8 not reported: $out"
echo "hostile text: refused with a clear message, bounded memory; invalid UTF-8 reported"
