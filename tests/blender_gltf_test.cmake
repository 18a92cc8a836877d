# SPDX-License-Identifier: MIT
# dactyl export's skinned "Hello, World" imported by Blender's glTF importer
# (tests/blender/check_gltf.py): one armature of at least 16 bones, one
# mesh bound to it, and an action lasting the spelled duration. Run by
# ctest.
set(out "${WORK}/blender-export")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
execute_process(COMMAND ${DACTYL} export international "Hello, World" --out "${out}/hello.glb"
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dactyl export failed (${rc}):\n${stdout}${stderr}")
endif()
string(REGEX MATCH "([0-9.]+) s of animation" found "${stdout}")
set(duration "${CMAKE_MATCH_1}")
# --factory-startup: no user preferences or add-ons of the machine's user.
execute_process(COMMAND ${BLENDER} -b --factory-startup --python-exit-code 1
                        --python "${SCRIPT}" -- "${out}/hello.glb" "${duration}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
message(STATUS "${stdout}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "Blender's check of ${out}/hello.glb failed (${rc}):\n${stdout}${stderr}")
endif()
