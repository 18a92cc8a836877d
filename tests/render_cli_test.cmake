# SPDX-License-Identifier: MIT
# dactyl render end to end, headless: a frame, a PNG sequence, a GIF and a
# contact sheet of the bundled alphabet. Run by ctest.
set(out "${WORK}/render-cli")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}/frames")
function(run)
  execute_process(COMMAND ${DACTYL} render ${ARGN} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dactyl render ${ARGN} failed (${rc}):\n${stdout}${stderr}")
  endif()
endfunction()
run(international --text HI --out "${out}/hi.png" --view side --size 160x120)
run(international --text HI --frames "${out}/frames" --fps 10 --size 64x64)
run(international --text HI --gif "${out}/hi.gif" --fps 10 --size 64x64)
run(international --contact-sheet "${out}/sheet.png" --size 64x64)
foreach(f hi.png hi.gif sheet.png frames/frame_00000.png)
  if(NOT EXISTS "${out}/${f}")
    message(FATAL_ERROR "dactyl render wrote no ${f}")
  endif()
endforeach()
file(READ "${out}/hi.gif" head LIMIT 6 HEX)
if(NOT head STREQUAL "474946383961")  # "GIF89a"
  message(FATAL_ERROR "hi.gif is not a GIF89a file")
endif()
file(GLOB frames "${out}/frames/*.png")
list(LENGTH frames count)
if(count LESS 5)
  message(FATAL_ERROR "only ${count} frames for HI at 10 fps")
endif()
# A bad option fails with a message, and writes nothing.
execute_process(COMMAND ${DACTYL} render international --out "${out}/x.png" --size 3x3
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--size must be" OR EXISTS "${out}/x.png")
  message(FATAL_ERROR "a bad --size was not refused cleanly: ${err}")
endif()
file(REMOVE_RECURSE "${out}")
message(STATUS "${count} frames; render CLI works")
