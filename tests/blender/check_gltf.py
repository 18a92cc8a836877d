# SPDX-License-Identifier: MIT
# blender -b --factory-startup --python check_gltf.py -- FILE.glb DURATION
# Imports FILE with Blender's own glTF importer and checks that it reads as
# a rigged hand: exactly one armature object with at least 16 bones, exactly
# one mesh object bound to it (an Armature modifier on that armature or the
# armature as its parent, and vertex groups), and one action whose frame
# range, at the scene's frame rate, lasts DURATION seconds to within one
# frame. Exits with 1 on any mismatch (Blender itself exits with 0 when a
# --python script fails, so every failure ends in sys.exit(1)).
import sys
import traceback

# Debian's numpy has no numpy.bool, which Blender 3.4's glTF importer uses.
import numpy

numpy.bool = bool

import bpy  # noqa: E402


def check(path, duration):
    problems = []
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    objects = list(bpy.context.scene.objects)
    armatures = [o for o in objects if o.type == 'ARMATURE']
    meshes = [o for o in objects if o.type == 'MESH']
    if len(armatures) != 1:
        problems.append(f'{len(armatures)} armature objects, expected 1')
    if len(meshes) != 1:
        problems.append(f'{len(meshes)} mesh objects, expected 1')
    if len(armatures) == 1:
        armature = armatures[0]
        bones = len(armature.data.bones)
        print(f'armature {armature.name!r}: {bones} bones')
        if bones < 16:
            problems.append(f'{bones} bones, expected at least 16')
        for mesh in meshes:
            modified = any(m.type == 'ARMATURE' and m.object == armature for m in mesh.modifiers)
            parented = mesh.parent == armature
            print(f'mesh {mesh.name!r}: {len(mesh.data.vertices)} vertices, '
                  f'{len(mesh.vertex_groups)} vertex groups, armature modifier {modified}, '
                  f'parented {parented}')
            if not (modified or parented):
                problems.append(f'mesh {mesh.name!r} is not bound to the armature')
            if not mesh.vertex_groups:
                problems.append(f'mesh {mesh.name!r} has no vertex groups')
    actions = list(bpy.data.actions)
    fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
    if len(actions) != 1:
        problems.append(f'{len(actions)} actions, expected 1: {[a.name for a in actions]}')
    for action in actions:
        start, end = action.frame_range
        seconds = (end - start) / fps
        print(f'action {action.name!r}: frames {start:g}..{end:g} at {fps:g} fps = '
              f'{seconds:.3f} s (expected {duration:.3f} s)')
        if abs(seconds - duration) > 1 / fps:
            problems.append(f'the action lasts {seconds:.3f} s, expected {duration:.3f} s')
    return problems


def main():
    args = sys.argv[sys.argv.index('--') + 1:] if '--' in sys.argv else []
    if len(args) != 2:
        print('usage: blender -b --python check_gltf.py -- FILE.glb DURATION')
        sys.exit(2)
    try:
        problems = check(args[0], float(args[1]))
    except Exception:  # An importer failure is a failed check, not a pass.
        traceback.print_exc()
        problems = ['the import failed']
    for p in problems:
        print(f'FAIL: {p}')
    if problems:
        sys.exit(1)
    print(f'{args[0]}: Blender {bpy.app.version_string} imports it as a rigged hand')
    sys.exit(0)


main()
