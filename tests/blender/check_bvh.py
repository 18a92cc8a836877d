# SPDX-License-Identifier: MIT
# blender -b --factory-startup --python check_bvh.py -- FILE.bvh REFERENCE.json (r|l)
# Imports FILE with Blender's own BVH importer and checks it against our FK:
# exactly one armature object whose bones are the hand's 17 joints named
# after H-Anim (r_ or l_ as the third argument says), an action over the
# file's frames, and at three frames the thumb, index and pinky tips (the
# tails of r_thumb3, r_index3 and r_pinky3: their End Sites) within 1 mm
# of the positions in REFERENCE (tests/support/fingertip_reference_helper
# .cpp: metres of model space, +y up).
#
# The frame of reference: the file is in centimetres, +y up; the import
# scales by 0.01 (global_scale) to metres and turns +y up into Blender's +z
# up (axis_forward -Z, axis_up Y: the importer's defaults, what a user
# gets). The bone tails are taken back into model space by the inverse of
# that same axis conversion, so both sides are compared in metres of model
# space. File frame k (0-based) is scene frame FRAME_START + k (the
# importer keeps a rest pose of its own before the file's frames, as its
# internal frame 0, and keys only the file's).
# Exits with 1 on any mismatch (blender_check.py).
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_check  # noqa: E402 (sets numpy.bool before bpy's importers need it)

import bpy  # noqa: E402
from bpy_extras.io_utils import axis_conversion  # noqa: E402
from io_anim_bvh import import_bvh  # noqa: E402
from mathutils import Vector  # noqa: E402

# Blender 3.4's BVH importer opens the file with mode 'rU', which Debian's
# Python 3.11 no longer accepts ("ValueError: invalid mode: 'rU'"): its
# module gets an open() that drops the 'U' (universal newlines are
# Python 3's default anyway).
import_bvh.open = lambda file, mode='r', *args, **kwargs: open(file, mode.replace('U', ''), *args,
                                                                **kwargs)

JOINTS = ['elbow', 'wrist'] + [f'{digit}{k}' for digit in ('thumb', 'index', 'middle', 'ring',
                                                             'pinky') for k in (1, 2, 3)]
FRAME_START = 1
SCALE = 0.01  # Centimetres to metres.
TOLERANCE = 0.001  # Metres.


def check(path, reference, side):
    problems = []
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_anim.bvh(filepath=path, global_scale=SCALE, frame_start=FRAME_START,
                            axis_forward='-Z', axis_up='Y', rotate_mode='NATIVE')
    armatures = [o for o in bpy.context.scene.objects if o.type == 'ARMATURE']
    if len(armatures) != 1:
        return [f'{len(armatures)} armature objects, expected 1']
    armature = armatures[0]
    names = sorted(b.name for b in armature.data.bones)
    expected = sorted(f'{side}_{j}' for j in JOINTS)
    print(f'armature {armature.name!r}: {len(names)} bones')
    if names != expected:
        problems.append(f'bones {names}, expected {expected}')
        return problems
    # The importer keys frames FRAME_START .. FRAME_START + frames - 1.
    action = armature.animation_data.action if armature.animation_data else None
    if action is None:
        return problems + ['no action on the armature']
    start, end = action.frame_range
    print(f'action {action.name!r}: frames {start:g}..{end:g} of a file of '
          f'{reference["frames"]} frames')
    if (start, end) != (FRAME_START, FRAME_START + reference['frames'] - 1):
        problems.append(f'the action spans {start:g}..{end:g}, expected {FRAME_START}..'
                        f'{FRAME_START + reference["frames"] - 1}')
    to_model = axis_conversion(from_forward='-Z', from_up='Y').to_4x4().inverted()
    worst = 0
    for sample in reference['samples']:
        frame = FRAME_START + sample['frame']
        bpy.context.scene.frame_set(frame)
        bpy.context.view_layer.update()
        for bone, ours in sample['tips'].items():
            theirs = to_model @ (armature.matrix_world @ armature.pose.bones[bone].tail)
            error = (theirs - Vector(ours)).length
            worst = max(worst, error)
            print(f'frame {frame} (t = {sample["time"]:.4f} s) {bone}: Blender '
                  f'({theirs.x:.5f}, {theirs.y:.5f}, {theirs.z:.5f}) m, ours '
                  f'({ours[0]:.5f}, {ours[1]:.5f}, {ours[2]:.5f}) m: {error * 1000:.3f} mm')
            if error > TOLERANCE:
                problems.append(f'{bone} at frame {frame} is {error * 1000:.3f} mm from our FK')
    print(f'largest fingertip error {worst * 1000:.4f} mm')
    return problems


def check_file(path, reference_path, side):
    if side not in ('r', 'l'):
        return [f'the side is r or l, not {side!r}']
    with open(reference_path) as f:
        return check(path, json.load(f), side)


blender_check.run(check_file, 3, 'blender -b --python check_bvh.py -- FILE.bvh REFERENCE.json (r|l)',
                  'imports every joint; the fingertips are our FK\'s')
