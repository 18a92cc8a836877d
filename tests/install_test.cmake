# SPDX-License-Identifier: MIT
# Installs the build into a fresh prefix and checks that the installed
# program finds its data there. Run by ctest.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
foreach(f bin/dactyl share/dactyl/assets/hand/hand.json share/dactyl/alphabets/gesture.dtd)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND "${PREFIX}/bin/dactyl" check "${FIXTURE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed dactyl check failed:\n${out}${err}")
endif()
if(NOT out MATCHES "hand model: ${PREFIX}/bin/../share/dactyl/assets/hand/hand.json")
  message(FATAL_ERROR "installed dactyl did not use the installed data:\n${out}")
endif()
# An explicit --data wins over the installed data.
execute_process(COMMAND "${PREFIX}/bin/dactyl" check "${FIXTURE}" --data /nonexistent
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(rc EQUAL 0 OR NOT out MATCHES "/nonexistent/assets/hand/hand.json: error: cannot open")
  message(FATAL_ERROR "--data did not take precedence:\n${out}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
message(STATUS "install tree works")
