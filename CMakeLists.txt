# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(Dactyl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A compiler cache, when ccache is installed (scripts/debian-packages.txt): a
# rebuild, or a build of another clone of the same sources (CI's), compiles
# only what changed. Paths under the source folder are hashed relative to
# it (base_dir) and the build folder is not hashed, so clones share it.
option(DACTYL_CCACHE "Compile through ccache when it is installed" ON)
if(DACTYL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=true
      ${CCACHE_PROGRAM})
  endif()
endif()

option(DACTYL_BUILD_TESTS "Build the test suite" ON)
option(DACTYL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The libFuzzer targets (tests/fuzz, clang only): with it on, only the
# runtime core and the fuzzers are built (scripts/fuzz.sh).
option(DACTYL_FUZZ "Build only dactyl_core and the libFuzzer targets" OFF)
# The desktop programs (the player, the editor) and their window layer need
# GLFW, Dear ImGui and GTK 3. With it off, the runtime, the collision and GL
# libraries, the command-line tool and the runtime's and collision library's
# tests are built (scripts/cross_arm64.sh, docs/platforms.md).
option(DACTYL_DESKTOP "Build the player, the editor and their window layer" ON)
# FFmpeg (video export) and GTK 3 (the editor's file chooser) are not built
# for Windows (scripts/cross_windows.sh): without them, --video and video
# exports say "this build has no video export", and the path fields are
# typed (docs/platforms.md).
if(WIN32)
  set(DACTYL_DEFAULT_NATIVE_EXTRAS OFF)
else()
  set(DACTYL_DEFAULT_NATIVE_EXTRAS ON)
endif()
option(DACTYL_VIDEO "Video export (MP4, WebM) through FFmpeg" ${DACTYL_DEFAULT_NATIVE_EXTRAS})
option(DACTYL_GTK "The desktop programs' file chooser through GTK 3" ${DACTYL_DEFAULT_NATIVE_EXTRAS})
# Headless rendering: EGL's surfaceless platform, or where there is no EGL
# (Windows) a hidden GLFW window (runtime/gl/src/headless_context_*.cpp).
if(WIN32)
  set(DACTYL_HEADLESS_GLFW ON)
else()
  set(DACTYL_HEADLESS_GLFW OFF)
endif()

# GCC fuses a * b + c into one multiply-add wherever the processor has one
# (always on arm64; on x86-64 only in the AVX2 kernels, which are checked
# against the baseline ones), rounding once instead of twice. The partial
# release search then proves other candidates free at the edge: release
# suggest chose otherwise in 8 of 676 pairs on arm64. Elsewhere than x86-64
# the code rounds as the x86-64 baseline does (docs/platforms.md).
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_compile_options(-ffp-contract=off)
endif()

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
  if(DACTYL_VIDEO)
    # Video export (H.264 in MP4, VP9 in WebM).
    pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  endif()
endif()
if(NOT DACTYL_FUZZ AND (DACTYL_DESKTOP OR DACTYL_HEADLESS_GLFW))
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
endif()
if(NOT DACTYL_FUZZ AND DACTYL_DESKTOP)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  if(DACTYL_GTK)
    # The desktop's file chooser for the editor's path fields (GtkFileChooserNative).
    pkg_check_modules(GTK3 REQUIRED IMPORTED_TARGET gtk+-3.0)
  endif()
endif()

# Where the programs look for alphabets/ and assets/ when run from the build
# tree; installed programs look beside themselves (a zip-style tree), then in
# ../share/dactyl relative to themselves (runtime/src/io/data_paths.cpp).
set(DACTYL_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(DACTYL_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/dactyl")

add_subdirectory(runtime)
if(DACTYL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app)
add_subdirectory(runtime/apps)
if(DACTYL_DESKTOP)
  add_subdirectory(editor)
endif()

if(DACTYL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY alphabets assets DESTINATION ${DACTYL_INSTALL_DATA_DIR}
  COMPONENT programs PATTERN generator EXCLUDE)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT programs)
# The libraries, their headers and find_package(Dactyl); the .deb packages
# (docs/packaging.md).
include(cmake/DactylPackaging.cmake)
