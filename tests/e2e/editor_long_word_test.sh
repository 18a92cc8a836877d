#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A word preview text longer than 4 KB (xdotool under Xvfb): with a 4,200
# byte text in the box, typing a letter at its end and exporting the word
# as glTF gives the whole text plus the letter (the box held 4 KB: a longer
# text was shown empty, and typing replaced it with that letter). Run by
# ctest as
#   xvfb-run -a -s "-screen 0 1280x800x24 -noreset" editor_long_word_test.sh EDITOR FIXTURE DTD
source "$(dirname "$0")/editor_common.sh"
export HOME="$work"
# Fast timing, so that 2,800 letters export in a moment.
sed -i 's/"rotation_speed": [0-9.]*/"rotation_speed": 100000/; s/"translation_speed": [0-9.]*/"translation_speed": 100000/; s/"min_transition": [0-9.]*/"min_transition": 0.001/; s/"hold": [0-9.]*/"hold": 0.001/' \
  "$work/alphabet/alphabet.json"
text="$(python3 -c 'print("ab " * 1400, end="")')"
start_editor --tab word --word "$text" > "$work/out.txt"
click 380 625  # The word field
press End
xdotool type "a"
settle
click 23 11   # File
click 80 147  # Export word as glTF...
press Return
wait_for_line "^exported " "$work/out.txt" || fail "no export: $(cat "$work/out.txt")"
glb="$(grep -m1 '^exported ' "$work/out.txt" | cut -d' ' -f2-)"
python3 - "$glb" "${text}a" <<'PY' || fail "the exported text is not the whole text"
import json, struct, sys
data = open(sys.argv[1], "rb").read()
length = struct.unpack_from("<I", data, 12)[0]
gltf = json.loads(data[20:20 + length])
got = gltf["animations"][0]["extras"]["text"]
if got != sys.argv[2]:
    print(f"exported {len(got)} bytes ({got[:20]!r}...), not {len(sys.argv[2])}")
    sys.exit(1)
PY
echo "editor long word test: 1 passed, 0 failed"
