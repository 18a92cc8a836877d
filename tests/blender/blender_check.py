# SPDX-License-Identifier: MIT
# What the Blender checks (check_gltf.py, check_bvh.py) share: Debian's
# numpy made fit for Blender 3.4's importers, and the run of one check
# from the arguments after '--', ending in status 0 (passed), 1 (failed,
# each problem printed as "FAIL: ...") or 2 (usage). Blender itself exits
# with 0 when a --python script fails, so every failure ends in sys.exit.
import sys
import traceback

# Debian's numpy 1.24 has no numpy.bool, which Blender 3.4's importers use.
import numpy

numpy.bool = bool

import bpy  # noqa: E402


def run(check, count, usage, passed):
    """Calls check(*args) with the `count` arguments after '--'; it returns
    the problems found. `passed` is printed after the file's name when there
    are none."""
    args = sys.argv[sys.argv.index('--') + 1:] if '--' in sys.argv else []
    if len(args) != count:
        print(f'usage: {usage}')
        sys.exit(2)
    try:
        problems = check(*args)
    except Exception:  # An importer failure is a failed check, not a pass.
        traceback.print_exc()
        problems = ['the import failed']
    for p in problems:
        print(f'FAIL: {p}')
    if problems:
        sys.exit(1)
    print(f'{args[0]}: Blender {bpy.app.version_string} {passed}')
    sys.exit(0)
