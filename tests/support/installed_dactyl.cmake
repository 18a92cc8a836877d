# SPDX-License-Identifier: MIT
# What the install and package tests (tests/install_test.cmake,
# tests/package_test.cmake) check of an installed Dactyl, wherever it lies.
# Each fails with the command's output; fail() first removes DACTYL_TEMP.

function(fail message)
  if(DACTYL_TEMP)
    file(REMOVE_RECURSE "${DACTYL_TEMP}")
  endif()
  message(FATAL_ERROR "${message}")
endfunction()

# dactyl_temp_dir(VAR): a new empty folder outside the source and build
# trees ($TMPDIR or /tmp), in VAR and in DACTYL_TEMP (the caller's).
function(dactyl_temp_dir var)
  set(base "$ENV{TMPDIR}")
  if(NOT base)
    set(base /tmp)
  endif()
  string(RANDOM LENGTH 10 suffix)
  set(dir "${base}/dactyl-install-${suffix}")
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  # The programs see their own path with symbolic links resolved.
  file(REAL_PATH "${dir}" dir)
  set(${var} "${dir}" PARENT_SCOPE)
  set(DACTYL_TEMP "${dir}" PARENT_SCOPE)
endfunction()

# run_checked(VAR [IN DIR] COMMAND...): runs COMMAND (in DIR), fails unless
# it exits 0; its standard output goes to VAR.
function(run_checked var)
  set(command ${ARGN})
  set(cwd "${DACTYL_TEMP}")
  list(GET command 0 first)
  if(first STREQUAL "IN")
    list(GET command 1 cwd)
    list(REMOVE_AT command 0 1)
  endif()
  execute_process(COMMAND ${command} WORKING_DIRECTORY "${cwd}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " shown "${command}")
    fail("'${shown}' (in ${cwd}) failed (${rc}):\n${out}${err}")
  endif()
  set(${var} "${out}" PARENT_SCOPE)
endfunction()

# expect_contains(TEXT PART WHAT): fails unless TEXT holds PART literally.
function(expect_contains text part what)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    fail("${what}: expected '${part}' in:\n${text}")
  endif()
endfunction()

# check_installed_dactyl(BIN DATA CWD): BIN/dactyl, run in CWD with no
# --data, checks the bundled international alphabet, all 26 letters of it,
# and the hand model both from DATA (the folder holding alphabets/ and
# assets/ it must find by itself).
function(check_installed_dactyl bin data cwd)
  file(MAKE_DIRECTORY "${cwd}")
  run_checked(out IN "${cwd}" "${bin}/dactyl" check international)
  expect_contains("${out}" "${data}/alphabets/international: International manual alphabet, 26 of 26 letters loaded"
                  "${bin}/dactyl check international")
  expect_contains("${out}" "hand model: ${data}/assets/hand/hand.json"
                  "${bin}/dactyl check international")
  expect_contains("${out}" "0 errors, 0 warnings" "${bin}/dactyl check international")
endfunction()

# check_consumer(SOURCE PREFIX BIN BUILD): configures and builds
# tests/install_consumer against the Dactyl under PREFIX only (no package
# registry, no build tree), runs it on "hello" and checks that it loaded
# the 26 letters from PREFIX's data and printed the timeline BIN/dactyl
# spell prints: the same letters with the same starts and durations.
function(check_consumer source prefix bin build)
  # With the compiler and flags the libraries were built with (the
  # sanitizer build's static libraries need its flags to link).
  run_checked(out ${CMAKE_COMMAND} -S "${source}/tests/install_consumer" -B "${build}"
              -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
              -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX}"
              "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
              "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}")
  expect_contains("${out}" "Dactyl 0.1.0 from ${prefix}/" "find_package(Dactyl)")
  run_checked(out ${CMAKE_COMMAND} --build "${build}")
  run_checked(spelled "${build}/spell_word" hello)
  expect_contains("${spelled}" "international (26 letters)" "spell_word")
  string(REGEX MATCH "alphabet: ([^\n]*)/alphabets/international" found "${spelled}")
  file(REAL_PATH "${CMAKE_MATCH_1}" data)
  file(REAL_PATH "${prefix}/share/dactyl" installed)
  if(NOT data STREQUAL installed)
    fail("spell_word loaded its alphabet from ${data}, not ${installed}:\n${spelled}")
  endif()

  # `dactyl spell` rows: "   1  h           0.000    0.520    0.200  played ...".
  run_checked(reference "${bin}/dactyl" spell international hello)
  string(REGEX MATCHALL "\n +[0-9]+  [^ ]+ +[0-9.]+ +[0-9.]+" rows "${reference}")
  set(expected "")
  foreach(row IN LISTS rows)
    string(REGEX MATCH "  ([^ ]+) +([0-9.]+) +([0-9.]+)$" _ "${row}")
    string(APPEND expected "letter ${CMAKE_MATCH_1} start ${CMAKE_MATCH_2} duration ${CMAKE_MATCH_3}\n")
  endforeach()
  list(LENGTH rows n)
  if(NOT n EQUAL 5)
    fail("dactyl spell international hello: expected 5 letters:\n${reference}")
  endif()
  expect_contains("${spelled}" "${expected}5 letters in " "spell_word's timeline against dactyl spell's")
  expect_contains("${spelled}" "0 characters not spelled\ncamera: viewer view from" "spell_word")
endfunction()
