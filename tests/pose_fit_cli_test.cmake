# SPDX-License-Identifier: MIT
# dactyl pose fit: the W hold's landmarks (from our FK, 1.2 mm of noise, in
# MediaPipe's world layout) give back W's bent pinky and spread fingers,
# printed and then written into a letter of a copy of the fixture (which
# still validates); bad files and bad options get a clear message and
# change nothing. Run by ctest with DACTYL, SOURCE, FIXTURE, XMLLINT, WORK.
set(out "${WORK}/pose-fit-cli")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
file(COPY "${FIXTURE}/" DESTINATION "${out}/alphabet")
set(w "${SOURCE}/tests/data/landmarks/W_world.json")

# EXPECT is the exit status, then what stdout and stderr together must hold.
function(expect status needle)
  execute_process(COMMAND ${DACTYL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL status)
    message(FATAL_ERROR "dactyl ${ARGN}: status ${rc}, not ${status}:\n${o}${e}")
  endif()
  if(NOT "${o}${e}" MATCHES "${needle}")
    message(FATAL_ERROR "dactyl ${ARGN}: the output lacks '${needle}':\n${o}${e}")
  endif()
endfunction()

expect(0 "<ring_1z>-1[0-9][.][0-9]</ring_1z>.*<pinky_1x>9[0-9][.][0-9]</pinky_1x>.*pinky_tip +[0-9][.][0-9]\nrms [0-4][.][0-9] mm"
       pose fit "${w}")
file(READ "${out}/alphabet/A.xml" before)
expect(0 "wrote phase 1 of A to" pose fit "${w}" "${out}/alphabet" --letter A --phase 1)
file(READ "${out}/alphabet/A.xml" after)
if(before STREQUAL after OR NOT after MATCHES "<pinky_1x>9[0-9]")
  message(FATAL_ERROR "A.xml's first phase is not the fitted W:\n${after}")
endif()
execute_process(COMMAND ${XMLLINT} --noout --dtdvalid "${SOURCE}/alphabets/gesture.dtd"
                "${out}/alphabet/A.xml" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the written A.xml does not validate")
endif()

# Bad input: the file and what is wrong; nothing written.
file(WRITE "${out}/twenty.json" "{\"format\": \"dactyl-hand-landmarks\", \"version\": 1,
\"space\": \"world\", \"landmarks\": [[0,0,0],[1,0,0],[2,0,0],[3,0,0],[4,0,0],[5,0,0],[6,0,0],
[7,0,0],[8,0,0],[9,0,0],[0,1,0],[1,1,0],[2,1,0],[3,1,0],[4,1,0],[5,1,0],[6,1,0],[7,1,0],
[8,1,0],[9,1,0]]}")
expect(1 "twenty.json:2: error: 20 landmarks; MediaPipe Hands gives 21" pose fit "${out}/twenty.json")
expect(1 "missing.json" pose fit "${out}/missing.json")
file(READ "${out}/alphabet/A.xml" now)
expect(2 "Usage: dactyl pose fit" pose fit "${w}" "${out}/alphabet" --letter A)
expect(2 "--phase" pose fit "${w}" "${out}/alphabet" --letter A --phase 9)
expect(2 "no loaded letter 'Q'" pose fit "${w}" "${out}/alphabet" --letter Q --phase 1)
file(READ "${out}/alphabet/A.xml" later)
if(NOT now STREQUAL later)
  message(FATAL_ERROR "a refused command changed A.xml")
endif()
