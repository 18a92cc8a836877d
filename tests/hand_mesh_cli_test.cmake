# SPDX-License-Identifier: MIT
# The hand a program draws, chosen on the command line: dactyl render draws
# the skinned hand by default, the segments with --mesh segments (a
# different picture), the WebXR hand with --hand and --hand-map; and every
# wrong choice gets a clear message and no output. Run by ctest with DACTYL,
# SOURCE, WEBXR (the npm package's right.glb; its left.glb beside it) and WORK.
set(out "${WORK}/hand-mesh-cli")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
set(map "${SOURCE}/assets/hand/webxr-generic-hand.map.json")
if(NOT EXISTS "${WEBXR}")
  message(FATAL_ERROR "${WEBXR} is missing: run npm ci in tests/js (bash scripts/setup.sh test)")
endif()

# EXPECT is the exit status, then the words its stderr must hold.
function(expect status needle)
  execute_process(COMMAND ${DACTYL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL status)
    message(FATAL_ERROR "dactyl ${ARGN}: status ${rc}, not ${status}:\n${o}${e}")
  endif()
  if(NOT needle STREQUAL "" AND NOT e MATCHES "${needle}")
    message(FATAL_ERROR "dactyl ${ARGN}: stderr lacks '${needle}':\n${e}")
  endif()
endfunction()

expect(0 "" render international --text B --out "${out}/skin.png" --size 96x96)
expect(0 "" render international --text B --out "${out}/segments.png" --size 96x96
       --mesh segments)
expect(0 "" render international --text B --out "${out}/webxr.png" --size 96x96
       --hand "${WEBXR}" --hand-map "${map}")
file(SHA256 "${out}/skin.png" skin)
file(SHA256 "${out}/segments.png" segments)
file(SHA256 "${out}/webxr.png" webxr)
if(skin STREQUAL segments OR skin STREQUAL webxr OR segments STREQUAL webxr)
  message(FATAL_ERROR "the skin, the segments and the WebXR hand drew the same picture")
endif()
# The WebXR left hand, worn with its mirroring map, as the left hand.
get_filename_component(webxr_dir "${WEBXR}" DIRECTORY)
expect(0 "" render international --text B --out "${out}/webxr-left.png" --size 96x96 --left
       --hand "${webxr_dir}/left.glb" --hand-map "${SOURCE}/assets/hand/webxr-generic-left-hand.map.json")
file(SHA256 "${out}/webxr-left.png" webxr_left)
if(webxr_left STREQUAL webxr)
  message(FATAL_ERROR "the WebXR left hand with --left drew the right hand's picture")
endif()

# Wrong choices: a message naming what is wrong, no picture.
expect(2 "--mesh must be skin or segments, not 'cubes'"
       render international --text B --out "${out}/x.png" --mesh cubes)
expect(2 "--hand-map goes with --hand"
       render international --text B --out "${out}/x.png" --hand-map "${map}")
expect(2 "cannot go with --mesh segments"
       render international --text B --out "${out}/x.png" --hand "${WEBXR}" --mesh segments)
expect(1 "nothing.glb" render international --text B --out "${out}/x.png"
       --hand "${out}/nothing.glb")
# A glTF without a skin: the segments export.
expect(0 "" export international B --out "${out}/segments.glb" --mesh segments)
expect(1 "no skinned mesh" render international --text B --out "${out}/x.png"
       --hand "${out}/segments.glb")
# A mapping file that is not JSON, one that names a node we lack: file:line.
file(WRITE "${out}/bad.json" "{\n  \"format\": \"dactyl-hand-map\",\n  oops\n}\n")
expect(1 "bad.json:3" render international --text B --out "${out}/x.png"
       --hand "${WEBXR}" --hand-map "${out}/bad.json")
file(READ "${map}" text)
string(REPLACE "\"index_1\"" "\"index_9\"" text "${text}")
file(WRITE "${out}/unknown.json" "${text}")
expect(1 "unknown.json:[0-9]+: .*index_9" render international --text B --out "${out}/x.png"
       --hand "${WEBXR}" --hand-map "${out}/unknown.json")
if(EXISTS "${out}/x.png")
  message(FATAL_ERROR "a refused hand still wrote x.png")
endif()
# The rigged hand exports as it draws: one skin of its 25 joints.
expect(0 "" export international B --out "${out}/webxr.glb" --hand "${WEBXR}" --hand-map "${map}")
