# SPDX-License-Identifier: MIT
# dactyl_core: hand model, FK, gestures, timing, release table, speller and
# their files. No GL, no GUI, no window.
add_library(dactyl_core STATIC
  src/alphabet.cpp
  src/alphabet_collisions.cpp
  src/alphabet_io.cpp
  src/batch_kinematics.cpp
  src/collision.cpp
  src/data_paths.cpp
  src/dof.cpp
  src/file_util.cpp
  src/forward_kinematics.cpp
  src/gesture_io.cpp
  src/gltf_export.cpp
  src/hand_model.cpp
  src/hand_model_io.cpp
  src/json_util.cpp
  src/mesh_io.cpp
  src/number_format.cpp
  src/problem.cpp
  src/release_table.cpp
  src/release_table_io.cpp
  src/release_tuning.cpp
  src/sample.cpp
  src/speller.cpp
  src/text_segments.cpp
  src/timing.cpp
  src/transition_sweep.cpp
  src/xml_util.cpp
)
target_include_directories(dactyl_core PUBLIC include PRIVATE src)
target_link_libraries(dactyl_core PRIVATE tinyxml2::tinyxml2
  nlohmann_json::nlohmann_json PkgConfig::UTF8PROC
  tinyobjloader::tinyobjloader)
target_compile_options(dactyl_core PRIVATE -Wall -Wextra)
# The batch kernels' square roots become one vector instruction when they
# need not set errno (their arguments are never negative).
set_source_files_properties(src/batch_kinematics.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi")
target_compile_definitions(dactyl_core PRIVATE
  DACTYL_SOURCE_DATA_DIR="${DACTYL_SOURCE_DATA_DIR}")

# Writes assets/hand/*.obj from assets/hand/hand.json (docs/hand-meshes.md).
# A developer tool: not installed.
add_executable(dactyl-hand-mesh-generator
  ${PROJECT_SOURCE_DIR}/assets/hand/generator/hand_mesh_generator.cpp)
target_link_libraries(dactyl-hand-mesh-generator PRIVATE dactyl_core)
target_compile_options(dactyl-hand-mesh-generator PRIVATE -Wall -Wextra)

if(NOT DACTYL_FUZZ)
  add_subdirectory(gl)
  add_subdirectory(apps)
endif()
