# SPDX-License-Identifier: MIT
# dactyl render and export never write over an alphabet's own files: each
# output must have its format's extension, and an output that is the
# manifest, a letter's gesture file or the release table of the alphabet
# being rendered (by any path: ./A.gif, a/../A.gif, a symbolic link) is
# refused before anything is rendered, the file left as it was. Runs on a
# copy of the fixture whose files are named like outputs, and on a plain
# copy.
#   cmake -DDACTYL=... -DFIXTURE=... -DWORK=... -P output_files_cli_test.cmake
set(work "${WORK}/output-files-cli")
set(alpha "${work}/alpha")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}/sub")
file(COPY "${FIXTURE}/" DESTINATION "${alpha}")
file(COPY "${FIXTURE}/" DESTINATION "${work}/plain")
# Letters and the release table under output-like names.
file(READ "${alpha}/alphabet.json" manifest)
foreach(pair "A.xml=A.gif" "B.xml=B.glb" "C.xml=C.bin" "E.xml=frame_00000.png"
             "release.xml=release.png")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  file(RENAME "${alpha}/${from}" "${alpha}/${to}")
  string(REPLACE "\"${from}\"" "\"${to}\"" manifest "${manifest}")
endforeach()
file(WRITE "${alpha}/alphabet.json" "${manifest}")
file(CREATE_LINK "${alpha}/A.gif" "${work}/link.gif" SYMBOLIC)
file(GLOB_RECURSE originals RELATIVE "${work}" "${work}/*")
foreach(f ${originals})
  file(SHA256 "${work}/${f}" "sum_${f}")
endforeach()

# Runs dactyl ARGS... in `dir`; it must fail with status `status` and a
# message matching `pattern`, and leave every file alone.
function(refused dir status pattern)
  execute_process(COMMAND ${DACTYL} ${ARGN} WORKING_DIRECTORY "${dir}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL status OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "dactyl ${ARGN} (in ${dir}): status ${rc}, not ${status} "
                        "with a message matching '${pattern}':\n${out}${err}")
  endif()
  file(GLOB_RECURSE now RELATIVE "${work}" "${work}/*")
  if(NOT now STREQUAL originals)
    message(FATAL_ERROR "dactyl ${ARGN}: the files are now ${now}")
  endif()
  foreach(f ${originals})
    file(SHA256 "${work}/${f}" sum)
    if(NOT sum STREQUAL sum_${f})
      message(FATAL_ERROR "dactyl ${ARGN} changed ${f}")
    endif()
  endforeach()
endfunction()

set(small --size 16x16 --fps 5)
set(no "refusing to overwrite")
# Outputs named like an alphabet's own files, by every kind of path.
refused("${work}" 1 "--gif: ${no} .*A.gif: it is the gesture file of letter 'A'"
        render "${alpha}" --text A --gif "${alpha}/A.gif" ${small})
refused("${alpha}" 1 "${no} ./A.gif" render . --text A --gif ./A.gif ${small})
refused("${work}" 1 "${no} link.gif: it is the gesture file of letter 'A'"
        render "${alpha}" --text A --gif link.gif ${small})
refused("${work}" 1 "--out: ${no} .*: it is the release table"
        render "${alpha}" --text A --out "${alpha}/release.png" ${small})
refused("${work}" 1 "--contact-sheet: ${no} .*: it is the release table"
        render "${alpha}" --contact-sheet "sub/../alpha/release.png" ${small})
refused("${work}" 1 "--frames: ${no} .*frame_00000.png: it is the gesture file of letter 'E'"
        render "${alpha}" --text A --frames "${alpha}" ${small})
refused("${work}" 1 "--out: ${no} .*B.glb: it is the gesture file of letter 'B'"
        export "${alpha}" --text A --out "${alpha}/B.glb")
refused("${alpha}" 1 "--out: ${no} C.bin: it is the gesture file of letter 'C'"
        export . --text A --out C.gltf)
# The wrong extension is a usage error, found before anything is loaded.
refused("${work}/plain" 2 "A.xml: the file name must end in .gif"
        render . --text A --gif A.xml ${small})
refused("${work}/plain" 2 "alphabet.json: the file name must end in .png"
        render . --contact-sheet alphabet.json ${small})
refused("${work}/plain" 2 "release.xml: the file name must end in .png"
        render . --text A --out release.xml ${small})
refused("${work}/plain" 2 "A.xml: the file name must end in .glb, .gltf or .bvh"
        export . --text A --out A.xml)

# Other files are written as before, the alphabet's folder included.
execute_process(COMMAND ${DACTYL} render "${alpha}" --text A --gif "${alpha}/new.gif" ${small}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${alpha}/new.gif")
  message(FATAL_ERROR "a new GIF beside the alphabet's files was refused (${rc}): ${err}")
endif()
file(REMOVE_RECURSE "${work}")
message(STATUS "render and export refuse to overwrite an alphabet's files")
