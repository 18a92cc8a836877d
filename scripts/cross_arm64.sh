#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Linux on arm64: cross-builds the runtime, the command-line tool and the
# runtime's and collision library's tests with Debian's cross compiler and
# Debian's arm64 packages (cmake/aarch64-linux-gnu.cmake, DACTYL_DESKTOP=OFF),
# runs the tests under qemu-user, and runs `dactyl check`, `spell` and
# `release suggest --all` on the bundled alphabet both under qemu and as a
# native x86-64 build: the outputs must be the same, byte for byte
# (docs/platforms.md).
#   bash scripts/cross_arm64.sh
# Installs what is missing from scripts/debian-packages-arm64.txt (adding
# the arm64 architecture to dpkg first; it refuses when apt would remove a
# package) and, like scripts/setup.sh test, the tests' npm data. ARM64_BUILD_DIR (default: build-arm64) holds arm64/, native/ and
# out/ (the outputs compared); JOBS (default: nproc) the build's jobs.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
top="${ARM64_BUILD_DIR:-$root/build-arm64}"
jobs="${JOBS:-$(nproc)}"
sysroot=/usr/aarch64-linux-gnu
start=$SECONDS
stages=()
NAME=cross_arm64
# shellcheck source=scripts/cross_common.sh
source "$root/scripts/cross_common.sh"

install_arm64_packages() {
  local sudo="" missing=()
  [[ "$(id -u)" -ne 0 ]] && sudo="sudo"
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    echo "cross_arm64: adding the arm64 architecture to dpkg"
    $sudo dpkg --add-architecture arm64
  fi
  mapfile -t missing < <(missing_packages "$root/scripts/debian-packages-arm64.txt")
  ((${#missing[@]})) || return 0
  echo "cross_arm64: installing ${missing[*]}"
  $sudo apt-get update -qq
  # Multiarch packages must match their amd64 twins' versions: apt may
  # upgrade amd64 packages to do so, but must never remove one.
  local plan
  plan="$(DEBIAN_FRONTEND=noninteractive $sudo apt-get install -s --no-install-recommends \
    "${missing[@]}")"
  if grep -q '^Remv' <<< "$plan"; then
    echo "cross_arm64: apt would remove packages to install the arm64 ones; not going on:" >&2
    grep '^Remv' <<< "$plan" >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

install_arm64_packages
install_test_data
stage_done "arm64 packages, test data"

native="$top/native"
configure_and_build "$native" dactyl -- -DDACTYL_DESKTOP=OFF -DDACTYL_BUILD_TESTS=OFF
stage_done "native build (dactyl)"

arm64="$top/arm64"
configure_and_build "$arm64" dactyl dactyl_runtime_tests dactyl_collision_tests -- \
  -DDACTYL_DESKTOP=OFF --toolchain "$root/cmake/aarch64-linux-gnu.cmake"
stage_done "arm64 cross-build"

# Every program run below is an arm64 one, not a native build by mistake.
for prog in runtime/apps/dactyl tests/dactyl_runtime_tests tests/dactyl_collision_tests; do
  if ! readelf -h "$arm64/$prog" | grep -q 'Machine:.*AArch64'; then
    echo "cross_arm64: $arm64/$prog is not an arm64 program" >&2
    exit 1
  fi
done
qemu=(qemu-aarch64-static -L "$sysroot")

echo "cross_arm64: the runtime's tests under qemu-aarch64"
# CrashSafeSaveTest limits its child's file size (RLIMIT_FSIZE), which
# qemu-user applies to the emulator itself: the child spins for ever. It is
# left out here, not passed (docs/platforms.md).
echo "cross_arm64: not run under qemu: CrashSafeSaveTest.AFailedWriteReportsTheFileAndKeepsTheOldOne"
"${qemu[@]}" "$arm64/tests/dactyl_runtime_tests" --gtest_brief=1 \
  --gtest_filter=-CrashSafeSaveTest.AFailedWriteReportsTheFileAndKeepsTheOldOne
stage_done "runtime tests (qemu)"
echo "cross_arm64: the collision library's tests under qemu-aarch64"
"${qemu[@]}" "$arm64/tests/dactyl_collision_tests" --gtest_brief=1
stage_done "collision tests (qemu)"

out="$top/out"
rm -rf "$out"
run_cli "$out/x86-64" international "$native/runtime/apps/dactyl"
stage_done "CLI, native"
run_cli "$out/arm64" international "${qemu[@]}" "$arm64/runtime/apps/dactyl"
stage_done "CLI, arm64 (qemu)"

failed=0
compare_outputs "$out/x86-64" "$out/arm64" "on arm64 as on x86-64:"

echo "cross_arm64: stages"
printf '  %s\n' "${stages[@]}"
echo "cross_arm64: $((SECONDS - start)) s in all"
exit "$failed"
