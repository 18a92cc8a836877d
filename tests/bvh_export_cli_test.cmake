# SPDX-License-Identifier: MIT
# dactyl export --out FILE.bvh on the command line: it writes a BVH file
# (right and left names), and a wrong extension, glTF-only flags, a missing
# folder, a folder that is a file, a read-only file and (when not run as
# root) a read-only folder are refused with a message naming the file and
# leave no file under the target name, nor a temporary one beside it.
#   cmake -DDACTYL=... -DWORK=... -P bvh_export_cli_test.cmake
set(work "${WORK}/bvh-export-cli")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}/out")

# Runs dactyl export international A ARGS...; it must end with `status` and
# print a message matching `pattern`.
function(export_expecting status pattern)
  execute_process(COMMAND ${DACTYL} export international A ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL status OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "dactyl export international A ${ARGN}: status ${rc}, not ${status} "
                        "with a message matching '${pattern}':\n${out}${err}")
  endif()
endfunction()
include(${CMAKE_CURRENT_LIST_DIR}/support/only_files.cmake)

# Written: a hierarchy named after H-Anim and its motion.
export_expecting(0 "wrote .*a.bvh: 1 letters, .* 17 joints, [0-9]+ frames at 30 fps"
                 --out "${work}/out/a.bvh" --fps 30)
export_expecting(0 "wrote .*left.bvh" --out "${work}/out/left.bvh" --left)
file(READ "${work}/out/a.bvh" right)
file(READ "${work}/out/left.bvh" left)
foreach(want "^HIERARCHY\nROOT r_elbow\n" "JOINT r_wrist\n" "JOINT r_pinky3\n"
             "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"
             "\nMOTION\nFrames: [0-9]+\nFrame Time: 0.0333333333\n")
  if(NOT right MATCHES "${want}")
    message(FATAL_ERROR "${work}/out/a.bvh lacks '${want}'")
  endif()
endforeach()
if(NOT left MATCHES "ROOT l_elbow\n" OR left MATCHES "r_")
  message(FATAL_ERROR "${work}/out/left.bvh is not named for a left hand")
endif()

# An unknown extension is a usage error found before anything is loaded.
export_expecting(2 "dactyl: .*x.bvhx: the file name must end in .glb, .gltf or .bvh"
                 --out "${work}/out/x.bvhx")
# The glTF's mesh flags mean nothing for a BVH.
export_expecting(2 "dactyl: .*m.bvh: --mesh shapes a glTF's mesh; a .bvh has none"
                 --out "${work}/out/m.bvh" --mesh segments)
only_files("${work}/out" a.bvh left.bvh)

# A folder that does not exist, and one that is a file.
export_expecting(1 "${work}/no/such/folder/a.bvh: error: " --out "${work}/no/such/folder/a.bvh")
file(WRITE "${work}/plain" "a file")
export_expecting(1 "${work}/plain/a.bvh: error: " --out "${work}/plain/a.bvh")
# A read-only file keeps its bytes (refused even for root).
file(WRITE "${work}/out/locked.bvh" "old")
file(CHMOD "${work}/out/locked.bvh" PERMISSIONS OWNER_READ GROUP_READ WORLD_READ)
export_expecting(1 "${work}/out/locked.bvh: error: .*read-only" --out "${work}/out/locked.bvh")
file(READ "${work}/out/locked.bvh" kept)
if(NOT kept STREQUAL "old")
  message(FATAL_ERROR "the read-only ${work}/out/locked.bvh was changed")
endif()
only_files("${work}/out" a.bvh left.bvh locked.bvh)
# A read-only folder; root may write there anyway, so only checked when a
# probe file cannot be made.
file(MAKE_DIRECTORY "${work}/ro")
file(CHMOD "${work}/ro" PERMISSIONS OWNER_READ OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
     WORLD_READ WORLD_EXECUTE)
execute_process(COMMAND touch "${work}/ro/probe" RESULT_VARIABLE probe OUTPUT_QUIET ERROR_QUIET)
if(probe EQUAL 0)
  file(REMOVE "${work}/ro/probe")
  message(STATUS "a read-only folder is writable for this user (root): not checked")
else()
  export_expecting(1 "${work}/ro/a.bvh: error: " --out "${work}/ro/a.bvh")
  only_files("${work}/ro")
endif()
file(CHMOD "${work}/ro" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
file(REMOVE_RECURSE "${work}")
message(STATUS "dactyl export writes .bvh files whole or not at all")
