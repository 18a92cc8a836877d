#!/bin/bash
# SPDX-License-Identifier: MIT
# Renders the DOF-limit sheet (docs/images/skin_limits.png): the bundled
# hand at both limits of every rotational DOF, the others at rest, one cell
# each, through `dactyl render --contact-sheet` of an alphabet made of those
# poses in a temporary folder. The limits are read from their table,
# runtime/src/model/dof.cpp.
#
#   scripts/skin_limits_sheet.sh [BUILD_DIR] [OUT.png] [dactyl render options]
#
# e.g. scripts/skin_limits_sheet.sh build /tmp/limits_side.png --view side
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/docs/images/skin_limits.png}"
shift $(($# < 2 ? $# : 2))
dactyl="$build/runtime/apps/dactyl"
[[ -x "$dactyl" ]] || { echo "$0: no $dactyl: build first" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 - "$work" "$root/runtime/src/model/dof.cpp" <<'PY'
import json, re, sys
work, table = sys.argv[1], sys.argv[2]
# (name, unit, min, max), in the table's order: {"wrist_x", kDeg, -70, 80, ...
row = re.compile(r'\{"(\w+)", k(Deg|Cm), (-?[\d.]+), (-?[\d.]+),')
dofs = [(m[1], m[2], float(m[3]), float(m[4])) for m in row.finditer(open(table).read())]
if len(dofs) != 21:
    sys.exit(f"skin_limits_sheet.sh: read {len(dofs)} DOFs from {table}, not 21")
letters = []
for name, unit, lo, hi in dofs:
    if unit != "Deg":
        continue
    for value in (lo, hi):
        label = f"{name} {value:g}"
        file = f"{name}_{'min' if value == lo else 'max'}.xml"
        def phase(at):
            body = "".join(f"    <{d}>{at if d == name else 0:g}</{d}>\n" for d, *_ in dofs)
            return f"  <phase>\n{body}  </phase>\n"
        with open(f"{work}/{file}", "w") as g:
            g.write('<?xml version="1.0" encoding="UTF-8"?>\n<gesture>\n')
            g.write(phase(value) + phase(0) + "</gesture>\n")
        letters.append({"letter": label, "file": file})
alphabet = {"format": "dactyl-alphabet", "version": 1, "name": "DOF limits",
            "language": "en", "handedness": "right", "letters": letters}
json.dump(alphabet, open(f"{work}/alphabet.json", "w"), indent=2)
PY
"$dactyl" render "$work" --contact-sheet "$out" --data "$root" "$@" 2>&1 | grep -v -e "no release table" -e "is identical to" || true
[[ -s "$out" ]]
