# SPDX-License-Identifier: MIT
# The bundled skin is what its generator makes of the hand model: run it
# into the build folder and compare the bytes with assets/hand/skin.glb (a
# changed hand model, capsule or generator needs the asset regenerated;
# docs/hand-meshes.md). Run by ctest with GENERATOR, ROOT and OUT.
execute_process(COMMAND ${GENERATOR} ${ROOT}/assets/hand/hand.json ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the generator failed (${rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${ROOT}/assets/hand/skin.glb
                RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "assets/hand/skin.glb is not what dactyl-hand-skin-generator writes now: "
                      "regenerate it (docs/hand-meshes.md)")
endif()
