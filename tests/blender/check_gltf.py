# SPDX-License-Identifier: MIT
# blender -b --factory-startup --python check_gltf.py -- FILE.glb DURATION
# Imports FILE with Blender's own glTF importer and checks that it reads as
# a rigged hand: exactly one armature object with at least 16 bones, exactly
# one mesh object bound to it (an Armature modifier on that armature or the
# armature as its parent, and vertex groups), and one action whose frame
# range, at the scene's frame rate, lasts DURATION seconds to within one
# frame; a skin with corrective shapes (morph targets) reads as shape keys
# with an action of their own, as long. Exits with 1 on any mismatch
# (blender_check.py).
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_check  # noqa: E402 (sets numpy.bool before bpy's importers need it)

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
    # The corrective shapes: shape keys past the basis, their weights animated.
    shape_keys = 0
    for mesh in meshes:
        keys = mesh.data.shape_keys
        if keys is None or len(keys.key_blocks) < 2:
            continue
        shape_keys = len(keys.key_blocks) - 1
        print(f'mesh {mesh.name!r}: shape keys {[k.name for k in keys.key_blocks[1:]]}')
        if keys.animation_data is None or keys.animation_data.action is None:
            problems.append(f'mesh {mesh.name!r}: its shape keys are not animated')
    actions = list(bpy.data.actions)
    fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
    expected = 1 + (shape_keys > 0)
    if len(actions) != expected:
        problems.append(f'{len(actions)} actions, expected {expected}: {[a.name for a in actions]}')
    for action in actions:
        start, end = action.frame_range
        seconds = (end - start) / fps
        print(f'action {action.name!r}: frames {start:g}..{end:g} at {fps:g} fps = '
              f'{seconds:.3f} s (expected {duration:.3f} s)')
        if abs(seconds - duration) > 1 / fps:
            problems.append(f'the action lasts {seconds:.3f} s, expected {duration:.3f} s')
    return problems


blender_check.run(lambda path, duration: check(path, float(duration)), 2,
                  'blender -b --python check_gltf.py -- FILE.glb DURATION',
                  'imports it as a rigged hand')
