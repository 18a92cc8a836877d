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
# The exports and the renderer report it alike and still write their files
# (the glTF's text keeps U+FFFD for the bad bytes).
for out_file in bad.glb bad.gltf bad.bvh; do
  out="$("$dactyl" export international --file "$work/bad.txt" --out "$work/$out_file" 2>&1)" ||
    fail "export to $out_file failed: $out"
  grep -qF "skipped '\\x??' at byte 2: invalid UTF-8" <<<"$out" || fail "export: not reported: $out"
  [[ -s "$work/$out_file" ]] || fail "export wrote no $out_file"
done
grep -qF $'"text": "AB\xef\xbf\xbd\xef\xbf\xbdC"' "$work/bad.gltf" || fail "the glTF's text is not AB<U+FFFD><U+FFFD>C"
out="$("$dactyl" render international --file "$work/bad.txt" --size 64x64 --out "$work/bad.png" 2>&1)" ||
  fail "render failed: $out"
grep -qF "skipped '\\x??' at byte 2: invalid UTF-8" <<<"$out" || fail "render: not reported: $out"
# A letter with 100,000 combining marks is shown cut, with its length; a
# control character as \xNN, so that it forges no line.
{ printf 'A'; for _ in $(seq 1000); do printf '\xcc\x81%.0s' $(seq 100); done; printf '\x1b[2K'; } > "$work/marks.txt"
out="$("$dactyl" spell international --file "$work/marks.txt")"
line="$(grep "^skipped" <<<"$out" | head -1)"
((${#line} < 200)) || fail "a 100,000-mark letter was echoed whole (${#line} characters)"
grep -q "(200001 bytes)" <<<"$line" || fail "the cut letter does not say its length: ${line:0:200}"
grep -q $'\x1b' <<<"$out" && fail "a control character was printed raw"
echo "hostile text: refused with a clear message, bounded memory; invalid UTF-8 reported"
