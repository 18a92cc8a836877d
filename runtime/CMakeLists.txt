# SPDX-License-Identifier: MIT
# dactyl_core: the hand model and its FK (model/), gestures, timing, the
# release table and the speller (motion/), their files (io/) and the glTF
# and BVH exports (export/). No GL, no GUI, no window, no collision code.
add_library(dactyl_core STATIC
  src/problem.cpp
  src/export/bvh_export.cpp
  src/export/gltf_alphabet_export.cpp
  src/export/gltf_builder.cpp
  src/export/gltf_export.cpp
  src/export/gltf_skinned_export.cpp
  src/analysis/confusability.cpp
  src/io/alphabet_io.cpp
  src/io/data_paths.cpp
  src/io/file_util.cpp
  src/io/gesture_io.cpp
  src/io/gltf_reader.cpp
  src/io/gltf_skin_io.cpp
  src/io/hand_map_io.cpp
  src/io/hand_model_io.cpp
  src/io/landmarks_io.cpp
  src/io/json_util.cpp
  src/io/mesh_io.cpp
  src/io/number_format.cpp
  $<IF:$<BOOL:${WIN32}>,src/io/platform_windows.cpp,src/io/platform_posix.cpp>
  src/io/reference_images_io.cpp
  src/io/release_table_io.cpp
  src/io/xml_util.cpp
  src/model/dof.cpp
  src/model/forward_kinematics.cpp
  src/model/hand_landmarks.cpp
  src/model/hand_model.cpp
  src/model/inverse_kinematics.cpp
  src/model/pose_fit.cpp
  src/model/skin.cpp
  src/model/skin_folds.cpp
  src/motion/alphabet.cpp
  src/motion/partial_release.cpp
  src/motion/release_table.cpp
  src/motion/sample.cpp
  src/motion/speller.cpp
  src/motion/text_segments.cpp
  src/motion/timing.cpp
)
target_include_directories(dactyl_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
# nlohmann-json is header-only and stays out of the public headers: an
# installed dactyl_core does not ask its users for it (cmake/DactylConfig.cmake.in
# finds the others, which a static library's users link).
target_link_libraries(dactyl_core PRIVATE tinyxml2::tinyxml2
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> PkgConfig::UTF8PROC
  tinyobjloader::tinyobjloader)
set_target_properties(dactyl_core PROPERTIES EXPORT_NAME core)
add_library(Dactyl::core ALIAS dactyl_core)
target_compile_options(dactyl_core PRIVATE -Wall -Wextra)
target_compile_definitions(dactyl_core PRIVATE
  DACTYL_SOURCE_DATA_DIR="${DACTYL_SOURCE_DATA_DIR}")

# Writes assets/hand/*.obj from assets/hand/hand.json (docs/hand-meshes.md).
# A developer tool: not installed.
add_executable(dactyl-hand-mesh-generator
  ${PROJECT_SOURCE_DIR}/assets/hand/generator/hand_mesh_generator.cpp)
target_link_libraries(dactyl-hand-mesh-generator PRIVATE dactyl_core)
target_compile_options(dactyl-hand-mesh-generator PRIVATE -Wall -Wextra)

if(NOT DACTYL_FUZZ)
  add_subdirectory(collision)
  add_subdirectory(gl)
endif()
