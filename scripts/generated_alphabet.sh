#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A large alphabet for timing the editor and the CLI: COUNT letters in DIR,
# copies of the international alphabet's gestures under new names (A0, B0,
# ... Z0, A1, ...), in an alphabet.json listing them, with no release table
# entries. Copy k has its first phase moved k / 1000 cm sideways (hand_tx),
# so that no two gestures are identical (each such pair would be a warning)
# while every collision verdict stays the original letter's.
#   bash scripts/generated_alphabet.sh 1000 /tmp/alphabet-1000
set -euo pipefail
count="${1:?usage: generated_alphabet.sh COUNT DIR}"
dir="${2:?usage: generated_alphabet.sh COUNT DIR}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source_dir="$root/alphabets/international"
mapfile -t names < <(jq -r '.letters[].letter' "$source_dir/alphabet.json")
mkdir -p "$dir"
entries=()
for ((i = 0; i < count; ++i)); do
  base="${names[i % ${#names[@]}]}"
  name="$base$((i / ${#names[@]}))"
  awk -v k="$((i / ${#names[@]}))" '
    !moved && /<hand_tx>/ {
      match($0, /<hand_tx>[^<]*</)
      value = substr($0, RSTART + 9, RLENGTH - 10) + k / 1000
      sub(/<hand_tx>[^<]*</, "<hand_tx>" value "<")
      moved = 1
    }
    { print }' "$source_dir/$base.xml" > "$dir/$name.xml"
  entries+=("{\"letter\": \"$name\", \"file\": \"$name.xml\"}")
done
printf '<?xml version="1.0" encoding="UTF-8"?>\n<release-table>\n</release-table>\n' \
  > "$dir/release.xml"
jq --argjson letters "[$(IFS=,; echo "${entries[*]}")]" \
  '.name = "Generated (\($letters | length) letters)" | .letters = $letters' \
  "$source_dir/alphabet.json" > "$dir/alphabet.json"
echo "wrote $count letters to $dir"
