#!/bin/bash
# SPDX-License-Identifier: MIT
# Renders the README's first picture (docs/images/hand.png): the bundled
# hand at the holds of the international W, A, Y and C, from the viewer's
# view above and from the side below, through `dactyl render --out` (each
# rendered a third as large again and its lower middle kept, closer than the
# default camera frames it), the cells joined with ImageMagick's convert.
#
#   scripts/readme_hand.sh [BUILD_DIR] [OUT.png] [CELL_WxH]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/docs/images/hand.png}"
cell="${3:-300x330}"
width="${cell%x*}" height="${cell#*x}"
render="$((width * 4 / 3))x$((height * 4 / 3))"
keep="${cell}+$((width / 6))+$((height / 5))"
dactyl="$build/runtime/apps/dactyl"
[[ -x "$dactyl" ]] || { echo "$0: no $dactyl: build first" >&2; exit 1; }
command -v convert >/dev/null || { echo "$0: no convert: install imagemagick" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
rows=()
for view in viewer side; do
  cells=()
  for letter in W A Y C; do
    "$dactyl" render "$root/alphabets/international" --data "$root" --text "$letter" \
      --view "$view" --size "$render" --out "$work/$view-$letter.png" >/dev/null
    convert "$work/$view-$letter.png" -crop "$keep" +repage "$work/$view-$letter-cell.png"
    # The hand's skin is redder than the grey-blue background: at least
    # 2 % of a cell must be skin.
    shown=$(convert "$work/$view-$letter-cell.png" -fx 'r - b > 0.08' -format '%[fx:mean > 0.02]' info:)
    [[ "$shown" == 1 ]] || { echo "$0: no hand in the $view cell of $letter" >&2; exit 1; }
    cells+=("$work/$view-$letter-cell.png")
  done
  convert "${cells[@]}" -bordercolor '#f4f4f4' -border 2 +append "$work/$view.png"
  rows+=("$work/$view.png")
done
# The two views differ: the side is not the viewer's view again.
differ=$(compare -metric AE -fuzz 10% "${rows[0]}" "${rows[1]}" null: 2>&1 || true)
(( ${differ%% *} > 1000 )) || { echo "$0: the side view draws as the viewer's ($differ pixels differ)" >&2; exit 1; }
convert "${rows[@]}" -append "$out"
echo "wrote $out ($(identify -format '%wx%h' "$out"), W A Y C from the viewer's view and the side)"
