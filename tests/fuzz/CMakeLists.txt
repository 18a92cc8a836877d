# SPDX-License-Identifier: MIT
# libFuzzer targets for every parser (scripts/fuzz.sh builds and runs them).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DACTYL_FUZZ needs clang (libFuzzer): CXX=clang++")
endif()
foreach(target gesture release_table manifest hand_model obj hand_map gltf_skin landmarks)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE dactyl_core)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(gltf_skin_fuzzer PRIVATE DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(landmarks_fuzzer PRIVATE DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
