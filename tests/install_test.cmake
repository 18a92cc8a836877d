# SPDX-License-Identifier: MIT
# cmake --install into a fresh prefix outside the build tree, then: the
# installed files; the installed program finds its data there by itself, and
# --data still wins; a program outside Dactyl's tree builds against
# find_package(Dactyl) and spells a word; the tree moved elsewhere, and a
# zip-style tree (the program with alphabets/ and assets/ beside it), still
# find their data. Run by ctest: -DBUILD=<build> -DSOURCE=<source>
# -DFIXTURE=<alphabet>.
include(${CMAKE_CURRENT_LIST_DIR}/support/installed_dactyl.cmake)

dactyl_temp_dir(temp)
set(prefix "${temp}/prefix")
run_checked(out ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")

foreach(f bin/dactyl bin/dactyl-play bin/dactyl-editor
    share/dactyl/assets/hand/hand.json share/dactyl/assets/hand/skin.glb
    share/dactyl/alphabets/gesture.dtd share/dactyl/alphabets/international/alphabet.json
    share/dactyl/alphabets/german/alphabet.json
    include/dactyl/motion/speller.h include/dactyl/collision/collision.h
    include/dactyl/gl/camera.h)
  if(NOT EXISTS "${prefix}/${f}")
    fail("not installed: ${f}")
  endif()
endforeach()
foreach(pattern lib*/libdactyl_core.a lib*/libdactyl_collision.a lib*/libdactyl_gl.a
    lib*/cmake/Dactyl/DactylConfig.cmake lib*/cmake/Dactyl/DactylConfigVersion.cmake
    lib*/cmake/Dactyl/DactylTargets.cmake)
  file(GLOB found "${prefix}/${pattern}")
  if(NOT found)
    fail("not installed: ${pattern}")
  endif()
endforeach()
# The headers are the public ones only, and the generators stay out.
file(GLOB_RECURSE installed_headers RELATIVE "${prefix}/include" "${prefix}/include/*")
foreach(h IN LISTS installed_headers)
  if(NOT h MATCHES "^dactyl/.*\\.h$")
    fail("not a public header: include/${h}")
  endif()
endforeach()
if(EXISTS "${prefix}/share/dactyl/assets/hand/generator")
  fail("the developer tools' sources were installed: share/dactyl/assets/hand/generator")
endif()

# The installed program uses the installed data, from any folder; an
# explicit --data wins over it.
check_installed_dactyl("${prefix}/bin" "${prefix}/bin/../share/dactyl" "${temp}/elsewhere")
run_checked(out "${prefix}/bin/dactyl" check "${FIXTURE}")
expect_contains("${out}" "hand model: ${prefix}/bin/../share/dactyl/assets/hand/hand.json"
                "installed dactyl check FIXTURE")
execute_process(COMMAND "${prefix}/bin/dactyl" check "${FIXTURE}" --data /nonexistent
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(rc EQUAL 0 OR NOT out MATCHES "/nonexistent/assets/hand/hand.json: error: cannot open")
  fail("--data did not take precedence:\n${out}")
endif()

# A program outside the tree, against find_package(Dactyl).
check_consumer("${SOURCE}" "${prefix}" "${prefix}/bin" "${temp}/consumer")

# Moved: nothing points back into the first prefix, which is gone.
file(RENAME "${prefix}" "${temp}/moved")
check_installed_dactyl("${temp}/moved/bin" "${temp}/moved/bin/../share/dactyl"
                       "${temp}/elsewhere")

# Zip-style: dactyl, alphabets/ and assets/ side by side.
file(MAKE_DIRECTORY "${temp}/zip")
file(COPY "${temp}/moved/bin/dactyl" "${temp}/moved/share/dactyl/alphabets"
     "${temp}/moved/share/dactyl/assets" DESTINATION "${temp}/zip")
file(REMOVE_RECURSE "${temp}/moved")
check_installed_dactyl("${temp}/zip" "${temp}/zip" "${temp}/elsewhere")

file(REMOVE_RECURSE "${temp}")
message(STATUS "install tree works")
