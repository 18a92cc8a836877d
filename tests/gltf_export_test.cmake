# SPDX-License-Identifier: MIT
# dactyl export end to end: "Hello, World" as a skinned .glb, as a
# left-handed skinned .gltf (+ .bin) and as the segments (--mesh segments),
# German "Schöne Straße" as straße.glb, the rest-only skinned hand (no
# animation) and two whole alphabets (--alphabet), each checked by the
# Khronos glTF validator (zero errors, zero warnings); with THREE set, the
# skinned and the segments .glb are also loaded by three.js in headless
# Chromium, which must see the exported duration and 17 hand nodes and
# render the hand, and
# for the skinned one (with REFERENCE, tests/support/gltf_reference_helper)
# put the fingertip and a skinned vertex within 1 mm of our FK at three
# times (a left-handed .glb too, against our FK mirrored), the alphabet's
# clip "J" is played by name the same way, and "PQ" (the wrist at its
# limit) checks the vertex the corrective shapes move farthest. Run by
# ctest.
set(out "${WORK}/gltf-export")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout
                  ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${rc}):\n${stdout}${stderr}")
  endif()
  message(STATUS "${stdout}")
  set(last_output "${stdout}" PARENT_SCOPE)
endfunction()
if(NOT EXISTS "${JS_DIR}/node_modules/gltf-validator")
  message(FATAL_ERROR "${JS_DIR}/node_modules is missing: run bash scripts/setup.sh test "
                      "(it installs the validator and three.js with npm ci)")
endif()
run(${DACTYL} export international "Hello, World" --out "${out}/hello.glb")
string(REGEX MATCH "([0-9.]+) s of animation" found "${last_output}")
set(duration "${CMAKE_MATCH_1}")
run(${DACTYL} export international --text "Hello, World" --left --fps 30
    --out "${out}/hello_left.gltf")
run(${DACTYL} export international "Hello, World" --mesh segments
    --out "${out}/hello_segments.glb")
if(NOT EXISTS "${out}/hello_left.bin")
  message(FATAL_ERROR "the .gltf export wrote no hello_left.bin beside it")
endif()
# Letters beyond A-Z, in a file name beyond ASCII: the German "Sch" is one
# letter (SCH), "ß" another, and the extras keep the text's own spelling.
run(${DACTYL} export german "Schöne Straße" --out "${out}/straße.glb")
file(STRINGS "${out}/straße.glb" glb ENCODING UTF-8 REGEX "\"letters\"")
foreach(piece "\"text\":\"Sch\"" "\"text\":\"ö\"" "\"text\":\"ß\"" "\"text\":\"Schöne Straße\"")
  string(FIND "${glb}" "${piece}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "straße.glb's extras lack ${piece}")
  endif()
endforeach()
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/hello.glb")
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/hello_left.gltf")
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/hello_segments.glb")
# The rigged hand alone, in its bind pose (no animation), as skin.glb is.
run(${REFERENCE} --rest "${out}/rest.glb")
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/rest.glb")
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/straße.glb")
# A whole alphabet, a letter's clip and its release clip a letter: the
# international one as a .glb, the German one (SCH, Ä, ß) left-handed as a
# .gltf at another rate and speed.
run(${DACTYL} export international --alphabet --out "${out}/alphabet.glb")
if(NOT last_output MATCHES "26 letters, 52 clips")
  message(FATAL_ERROR "the alphabet export did not write 52 clips: ${last_output}")
endif()
run(${DACTYL} export german --alphabet --left --fps 30 --speed 1.5
    --out "${out}/alphabet_german_left.gltf")
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/alphabet.glb")
run(${NODE} "${JS_DIR}/validate.mjs" "${out}/alphabet_german_left.gltf")
if(THREE)
  run(${REFERENCE} international "Hello, World" 60)
  file(WRITE "${out}/reference.json" "${last_output}")
  run(${NODE} "${JS_DIR}/three_check.mjs" "${out}/hello.glb" "${duration}" 17
      "${out}/three.png" --reference "${out}/reference.json")
  # The left hand: our FK mirrored.
  run(${DACTYL} export international "Hello, World" --left --out "${out}/hello_left.glb")
  run(${REFERENCE} international "Hello, World" 60 --left)
  file(WRITE "${out}/reference_left.json" "${last_output}")
  run(${NODE} "${JS_DIR}/three_check.mjs" "${out}/hello_left.glb" "${duration}" 17
      --reference "${out}/reference_left.json")
  run(${NODE} "${JS_DIR}/three_check.mjs" "${out}/hello_segments.glb" "${duration}" 17
      "${out}/three_segments.png")
  # The alphabet's clip "J" played alone: as long as J spelled alone up to
  # the end of its hold, and at three times within 1 mm of our FK.
  run(${REFERENCE} international J 60 --letter-clip)
  file(WRITE "${out}/reference_j.json" "${last_output}")
  string(JSON j_duration GET "${last_output}" duration)
  run(${NODE} "${JS_DIR}/three_check.mjs" "${out}/alphabet.glb" "${j_duration}" 17
      "${out}/three_alphabet_j.png" --reference "${out}/reference_j.json" --clip J)
  # P and Q bend the wrist to its limit: the vertex the corrective shapes
  # move farthest, morphed and skinned by three.js, within 1 mm of ours.
  run(${DACTYL} export international PQ --out "${out}/pq.glb")
  run(${REFERENCE} international PQ 60 --corrected)
  file(WRITE "${out}/reference_pq.json" "${last_output}")
  string(JSON pq_duration GET "${last_output}" duration)
  run(${NODE} "${JS_DIR}/three_check.mjs" "${out}/pq.glb" "${pq_duration}" 17
      "${out}/three_pq.png" --reference "${out}/reference_pq.json")
endif()
