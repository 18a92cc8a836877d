# SPDX-License-Identifier: MIT
# Cross-building for Linux on arm64 with Debian's cross compiler
# (g++-aarch64-linux-gnu) and Debian's arm64 packages (multiarch, after
# `dpkg --add-architecture arm64`); scripts/cross_arm64.sh uses it:
#   cmake -S . -B build-arm64 --toolchain cmake/aarch64-linux-gnu.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# The cross compiler's own libraries live in /usr/aarch64-linux-gnu; the
# arm64 packages' libraries, headers and CMake packages in Debian's
# multiarch folders (/usr/lib/aarch64-linux-gnu, /usr/include), which CMake
# searches for this CMAKE_LIBRARY_ARCHITECTURE under / and never the amd64
# ones. Programs (xmllint for the tests) are the build machine's.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# pkg-config reads only the arm64 .pc files and the architecture-free ones.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

# Test programs (gtest_discover_tests, ctest) run under qemu-user; binfmt
# need not be registered.
find_program(DACTYL_QEMU_AARCH64 qemu-aarch64-static qemu-aarch64)
if(DACTYL_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${DACTYL_QEMU_AARCH64} -L /usr/aarch64-linux-gnu)
endif()
