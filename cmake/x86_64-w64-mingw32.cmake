# SPDX-License-Identifier: MIT
# Cross-building for 64-bit Windows with Debian's MinGW-w64 compilers
# (g++-mingw-w64-x86-64, the posix thread model: std::thread needs it) and
# the dependencies that scripts/windows/build_deps.sh builds from Debian's
# source packages into one prefix; scripts/cross_windows.sh uses it:
#   cmake -S . -B build-windows/dactyl --toolchain cmake/x86_64-w64-mingw32.cmake
# The prefix is DACTYL_WINDOWS_PREFIX from the environment, or
# build-windows/prefix in this source tree.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc-posix)
set(CMAKE_CXX_COMPILER x86_64-w64-mingw32-g++-posix)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)

if(DEFINED ENV{DACTYL_WINDOWS_PREFIX} AND NOT "$ENV{DACTYL_WINDOWS_PREFIX}" STREQUAL "")
  set(DACTYL_WINDOWS_PREFIX "$ENV{DACTYL_WINDOWS_PREFIX}")
else()
  get_filename_component(DACTYL_WINDOWS_PREFIX
    "${CMAKE_CURRENT_LIST_DIR}/../build-windows/prefix" ABSOLUTE)
endif()

# Libraries, headers and CMake packages come only from the prefix and the
# MinGW runtime; programs (xmllint, pkg-config) are the build machine's.
set(CMAKE_FIND_ROOT_PATH "${DACTYL_WINDOWS_PREFIX}" /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config reads only the prefix's .pc files, with the static libraries'
# own dependencies (GLFW's gdi32, for one).
set(ENV{PKG_CONFIG_LIBDIR} "${DACTYL_WINDOWS_PREFIX}/lib/pkgconfig:${DACTYL_WINDOWS_PREFIX}/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")
set(PKG_CONFIG_ARGN --static)

# MinGW's <cmath> names M_PI only on request under -std=c++17 (no GNU
# extensions), as glibc's does unasked; the tests use it.
set(CMAKE_CXX_FLAGS_INIT "-D_USE_MATH_DEFINES")

# Every program links the C and C++ runtimes and winpthread statically: the
# .exe files need no MinGW DLL beside them.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -static-libgcc -static-libstdc++")

# Test programs (gtest_discover_tests, ctest) run under Wine; WINEPREFIX and
# WINEDEBUG come from the environment.
find_program(DACTYL_WINE64 NAMES wine64 wine PATHS /usr/lib/wine NO_CMAKE_FIND_ROOT_PATH)
if(DACTYL_WINE64)
  set(CMAKE_CROSSCOMPILING_EMULATOR "${DACTYL_WINE64}")
endif()
