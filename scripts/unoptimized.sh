#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The runtime's and the collision library's unit tests built by GCC at -O1 without further inlining
# help, in build-o1/: the SIMD kernels are compiled twice (baseline x86-64
# and AVX2) and GCC passes 32-byte vectors differently in the two, so an
# AVX2 kernel that calls a helper instead of inlining it computes garbage
# or crashes. The optimized builds inline everything and cannot show it;
# this one does (it segfaulted before the helpers were always inlined).
#   bash scripts/unoptimized.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${O1_BUILD_DIR:-$root/build-o1}"
mkdir -p "$build"
CXX=g++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None -DDACTYL_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="-O1 -g -fno-inline-small-functions" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"${JOBS:-$(nproc)}" --target dactyl_runtime_tests dactyl_collision_tests \
  > "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
"$build/tests/dactyl_runtime_tests" --gtest_brief=1
"$build/tests/dactyl_collision_tests" --gtest_brief=1
