#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `dactyl release suggest --write` never loses or misplaces a table:
# a letter that fails to load keeps its pairs; a table named as the
# manifest is never written (the manifest stays byte for byte); a table
# that exists but cannot be read is an error for `check` and is never
# written over. Run by ctest as release_write_test.sh DACTYL FIXTURE.
set -euo pipefail
dactyl="$1"
fixture="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
fresh() { rm -rf "$work/a"; cp -r "$fixture" "$work/a"; }

# 3. A broken letter keeps its pairs.
fresh
pairs_of_a() { grep -c 'from="A"\|to="A"' "$work/a/release.xml" || true; }
before="$(pairs_of_a)"
((before > 0)) || fail "the fixture has no pairs of A"
sed -i '0,/<hand_tx>[^<]*</s//<hand_tx>0,5</' "$work/a/A.xml"
"$dactyl" release suggest "$work/a" --write > "$work/out.txt" 2>&1 || true
[[ "$(pairs_of_a)" == "$before" ]] ||
  fail "--write with A broken kept $(pairs_of_a) of A's $before pairs"

# 2. A table named as the manifest is never written.
fresh
sed -i 's/"release_table": "release.xml"/"release_table": "alphabet.json"/' "$work/a/alphabet.json"
cp "$work/a/alphabet.json" "$work/manifest.json"
if "$dactyl" release suggest "$work/a" --write > "$work/out.txt" 2>&1; then
  fail "--write with the table named alphabet.json exited 0: $(cat "$work/out.txt")"
fi
cmp -s "$work/a/alphabet.json" "$work/manifest.json" || fail "--write wrote over the manifest"
grep -q "is the manifest's own file" "$work/out.txt" || fail "no message: $(cat "$work/out.txt")"

# 4. An unreadable table (a folder where the file should be, or one over
# the size limit) is an error, and is not written over.
fresh
head -c $((5 << 20)) /dev/zero | tr '\0' ' ' >> "$work/a/release.xml"
cp "$work/a/release.xml" "$work/table.xml"
if "$dactyl" check "$work/a" > "$work/out.txt" 2>&1; then
  fail "check passed an unreadable release table"
fi
grep -q "release.xml: error: release table: file too large" "$work/out.txt" ||
  fail "check did not name the table: $(head -c 2000 "$work/out.txt")"
"$dactyl" release suggest "$work/a" --write > "$work/out.txt" 2>&1 && fail "--write over an unreadable table exited 0"
cmp -s "$work/a/release.xml" "$work/table.xml" || fail "--write wrote over an unreadable table"
echo "release write test: 1 passed, 0 failed"
