# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(Dactyl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DACTYL_BUILD_TESTS "Build the test suite" ON)
option(DACTYL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The libFuzzer targets (tests/fuzz, clang only): with it on, only the
# runtime core and the fuzzers are built (scripts/fuzz.sh).
option(DACTYL_FUZZ "Build only dactyl_core and the libFuzzer targets" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
pkg_check_modules(UTF8PROC REQUIRED IMPORTED_TARGET libutf8proc)
if(NOT DACTYL_FUZZ)
  find_package(glm REQUIRED)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  find_package(GIF REQUIRED)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # The desktop's file chooser for the editor's path fields (GtkFileChooserNative).
  pkg_check_modules(GTK3 REQUIRED IMPORTED_TARGET gtk+-3.0)
endif()

# Where the programs look for alphabets/ and assets/ when run from the build
# tree; installed programs look in ../share/dactyl relative to themselves.
set(DACTYL_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(DACTYL_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/dactyl")

add_subdirectory(runtime)
if(DACTYL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app)
add_subdirectory(runtime/apps)
add_subdirectory(editor)

if(DACTYL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY alphabets assets DESTINATION ${DACTYL_INSTALL_DATA_DIR}
  PATTERN generator EXCLUDE)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
