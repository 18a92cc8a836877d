#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# View -> Hand mesh through real input (xdotool under Xvfb): Segments draws
# the rigid segments instead of the skinned hand, Skinned hand draws the
# very same picture as before, Ctrl+Z does not undo the choice (it is a
# view, not an edit), and the word's glTF export follows it (segments: no
# skin; the skinned hand: one skin). An editor started with --mesh
# segments can still switch to the skin. Run by ctest as
# editor_hand_mesh_test.sh EDITOR FIXTURE DTD.
source "$(dirname "$0")/editor_common.sh"

# viewport NAME: the middle of the window (the hand) as a PNG.
viewport() {
  settle
  import -window root -crop 560x460+320+80 +repage "$work/$1.png"
}
# hand_mesh ITEM_Y: View, Hand mesh, then the submenu item at y.
hand_mesh() {
  click 111 11  # View
  hover 140 202  # Hand mesh
  hover 470 202
  click 470 "$1"
}
skinned=202
segments=222
same() { [[ "$(compare -metric AE "$work/$1.png" "$work/$2.png" null: 2>&1)" == 0 ]]; }

start_editor
viewport skin
hand_mesh $segments
viewport segments
same skin segments && fail "View -> Hand mesh -> Segments changed nothing"
press ctrl+z
viewport after_undo
same segments after_undo || fail "Ctrl+Z undid the hand mesh, a view and not an edit"
hand_mesh $skinned
viewport skin_again
same skin skin_again || fail "Skinned hand did not bring the skinned hand back"
quit_editor

# The export follows the choice.
export HOME="$work/home"
mkdir -p "$HOME"
log="$work/editor.log"
start_editor --tab word --word "Hello" --mesh segments > "$log"
xdotool mousemove 305 767 click 1   # Export glTF... (the word panel)
settle
press Return
wait_for_line "^exported $HOME/hello.glb" "$log" || fail "no export: $(cat "$log")"
grep -aq '"skins"' "$HOME/hello.glb" && fail "with --mesh segments the export has a skin"
rm "$HOME/hello.glb"
hand_mesh $skinned
xdotool mousemove 305 767 click 1
settle
press Return
for _ in $(seq 50); do
  [[ "$(grep -c "^exported $HOME/hello.glb" "$log")" -ge 2 && -s "$HOME/hello.glb" ]] && break
  sleep 0.2
done
[[ -s "$HOME/hello.glb" ]] || fail "no second export: $(cat "$log")"
grep -aq '"skins"' "$HOME/hello.glb" || fail "after Skinned hand the export has no skin"
quit_editor
echo "hand mesh menu test: 5 passed, 0 failed"
