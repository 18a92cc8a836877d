# SPDX-License-Identifier: MIT
# dactyl export --alphabet from the command line: it writes every letter's
# two clips and says so; TEXT (or --text, --file) with it, --mesh segments,
# an extension that is not .glb or .gltf are usage errors with a message;
# a path that cannot be written is refused naming it; in none of these is
# a file (or a part of one) left under the target's name. Run by ctest.
set(out "${WORK}/export-alphabet-cli")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
# Runs dactyl with ARGN and requires exit code `want_rc` and `pattern` in
# what it printed.
function(expect want_rc pattern)
  execute_process(COMMAND ${DACTYL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr)
  if(NOT rc EQUAL want_rc)
    message(FATAL_ERROR "dactyl ${ARGN}: exit code ${rc}, expected ${want_rc}:\n"
                        "${stdout}${stderr}")
  endif()
  if(NOT "${stdout}${stderr}" MATCHES "${pattern}")
    message(FATAL_ERROR "dactyl ${ARGN} did not print '${pattern}':\n${stdout}${stderr}")
  endif()
  message(STATUS "dactyl ${ARGN}:\n${stdout}${stderr}")
endfunction()
include(${CMAKE_CURRENT_LIST_DIR}/support/only_files.cmake)

expect(2 "dactyl: --alphabet exports every letter of the alphabet: give no TEXT, --text or --file with it"
       export international A --alphabet --out "${out}/a.glb")
expect(2 "dactyl: --alphabet exports every letter of the alphabet: give no TEXT"
       export international --alphabet --text Hello --out "${out}/a.glb")
expect(2 "dactyl: --alphabet exports the skinned hand: --mesh segments is for a text's export"
       export international --alphabet --mesh segments --out "${out}/a.glb")
expect(2 "dactyl: ${out}/a.fbx: the file name must end in .glb, .gltf or .bvh"
       export international --alphabet --out "${out}/a.fbx")
expect(2 "dactyl: ${out}/a.bvh: --alphabet writes a glTF \\(.glb or .gltf\\) of clips"
       export international --alphabet --out "${out}/a.bvh")
only_files("${out}")
# A folder that is a file, and one that does not exist: the path named,
# nothing written.
file(WRITE "${out}/plain.txt" "not a folder\n")
expect(1 "${out}/plain.txt/a.glb: error: cannot write"
       export international --alphabet --out "${out}/plain.txt/a.glb")
expect(1 "${out}/missing/a.gltf: error: cannot write|${out}/missing/a.bin: error: cannot write"
       export international --alphabet --out "${out}/missing/a.gltf")
only_files("${out}" plain.txt)
# The whole alphabet: its letters and clips counted; the .gltf's buffer
# beside it.
expect(0 "wrote ${out}/alphabet.glb: 26 letters, 52 clips, [0-9.]+ s of animation, 17 joints, [0-9]+ samples, [0-9]+ KB"
       export international --alphabet --out "${out}/alphabet.glb")
expect(0 "wrote ${out}/alphabet.gltf: 31 letters, 62 clips"
       export german --alphabet --left --fps 30 --speed 1.5 --out "${out}/alphabet.gltf")
only_files("${out}" plain.txt alphabet.glb alphabet.gltf alphabet.bin)
# A letter that fails to load is skipped, saying so.
expect(0 "skipped letter 'B' \\(B.xml\\): it failed to load.*wrote ${out}/broken.glb: 2 letters, 4 clips"
       export "${FIXTURES}/broken_alphabet" --alphabet --out "${out}/broken.glb")
