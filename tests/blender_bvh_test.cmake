# SPDX-License-Identifier: MIT
# dactyl export's "Hello, World" as BVH, right and left hand, imported by
# Blender's BVH importer (tests/blender/check_bvh.py): every joint a bone,
# and three fingertips at three frames within 1 mm of our FK, whose
# positions tests/support/fingertip_reference_helper.cpp prints. Run by
# ctest.
set(out "${WORK}/blender-bvh")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
set(text "Hello, World")
set(fps 30)
foreach(side r l)
  set(flags)
  if(side STREQUAL "l")
    set(flags --left)
  endif()
  set(file "${out}/hello_${side}.bvh")
  execute_process(COMMAND ${DACTYL} export international "${text}" --out "${file}" --fps ${fps}
                          ${flags}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dactyl export failed (${rc}):\n${stdout}${stderr}")
  endif()
  execute_process(COMMAND ${REFERENCE} international "${text}" ${fps} ${flags}
                  RESULT_VARIABLE rc OUTPUT_FILE "${out}/tips_${side}.json" ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dactyl_fingertips failed (${rc}):\n${stderr}")
  endif()
  # --factory-startup: no user preferences or add-ons of the machine's user.
  execute_process(COMMAND ${BLENDER} -b --factory-startup --python-exit-code 1
                          --python "${SCRIPT}" -- "${file}" "${out}/tips_${side}.json" ${side}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  message(STATUS "${stdout}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "Blender's check of ${file} failed (${rc}):\n${stdout}${stderr}")
  endif()
endforeach()
