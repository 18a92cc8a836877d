# SPDX-License-Identifier: MIT
# dactyl render and export take output names whose extension is in
# capitals (HELLO.PNG, HELLO.GIF, HELLO.GLTF, HELLO.BVH) as in small
# letters, and write the files.
#   cmake -DDACTYL=... -DROOT=... -DOUT=folder -P extensions_in_capitals_test.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(run)
  execute_process(COMMAND ${DACTYL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dactyl ${ARGN}: exit ${rc}: ${out}${err}")
  endif()
endfunction()
set(ALPHABET ${ROOT}/alphabets/international)
run(render ${ALPHABET} AB --data ${ROOT} --size 64x64 --out ${OUT}/HELLO.PNG --gif ${OUT}/HELLO.GIF)
run(export ${ALPHABET} AB --data ${ROOT} --out ${OUT}/HELLO.GLTF)
run(export ${ALPHABET} AB --data ${ROOT} --out ${OUT}/HELLO.BVH)
foreach(f HELLO.PNG HELLO.GIF HELLO.GLTF HELLO.bin HELLO.BVH)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "no ${OUT}/${f}")
  endif()
endforeach()
message(STATUS "extensions in capitals: PNG, GIF, GLTF (with its .bin), BVH written")
