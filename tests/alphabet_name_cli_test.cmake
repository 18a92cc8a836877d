# SPDX-License-Identifier: MIT
# An alphabet named by a folder that exists is that folder, even when it
# holds no alphabet.json: `dactyl release suggest german --write` run beside
# an empty german/ fails on the missing manifest and never reaches (nor
# rewrites) the bundled alphabets/german. Runs on a copy of the data folder,
# so even a broken build cannot write the repository's files.
#   cmake -DDACTYL=... -DSOURCE=... -DWORK=... -P alphabet_name_cli_test.cmake
set(work "${WORK}/alphabet-name-cli")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}/data" "${work}/run/german")
file(COPY "${SOURCE}/alphabets" "${SOURCE}/assets" DESTINATION "${work}/data")
set(table "${work}/data/alphabets/german/release.xml")
file(SHA256 "${table}" before)
execute_process(COMMAND ${DACTYL} release suggest german --write --data "${work}/data"
                WORKING_DIRECTORY "${work}/run"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(SHA256 "${table}" after)
if(rc EQUAL 0 OR NOT err MATCHES "german/alphabet.json: error: " OR out MATCHES "wrote")
  message(FATAL_ERROR "release suggest german --write beside an empty german/ did not "
                      "fail on its missing manifest (status ${rc}):\n${out}${err}")
endif()
if(NOT after STREQUAL before)
  message(FATAL_ERROR "the bundled alphabets/german/release.xml was rewritten")
endif()
# A name that is no path at all still means the bundled alphabet.
execute_process(COMMAND ${DACTYL} spell german Hallo --data "${work}/data"
                WORKING_DIRECTORY "${work}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "5 letters")
  message(FATAL_ERROR "spell german (the bundled one) failed (${rc}):\n${out}${err}")
endif()
file(REMOVE_RECURSE "${work}")
message(STATUS "an existing folder is never swapped for the bundled alphabet")
