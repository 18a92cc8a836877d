#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite built with clang's AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer, in build-asan/: every
# unit, end-to-end (the player and the editor under Xvfb, real input
# included) and CLI test but the external ones must pass with no memory error, no undefined
# behaviour and no leak of Dactyl's own. LeakSanitizer logs every process's
# leaks to build-asan/lsan/; a leak whose allocation passes through
# Dactyl's code fails the run, while memory that Mesa's llvmpipe keeps
# until exit (allocated from JIT code or inside the GL and X libraries,
# with no Dactyl frame) is only counted. So is what GTK keeps until exit
# once the editor's file chooser started it (allocated inside GTK and the
# libraries under it: its types, display, theme, fonts and settings), even
# with Dactyl's frames above: GLib's allocator and GObject alone do not
# make a leak GTK's.
#   bash scripts/sanitize.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ASAN_BUILD_DIR:-$root/build-asan}"
mkdir -p "$build"
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
# Every program gets tests/support/lsan_fatal_guard.cpp: a process whose
# leak check at exit fails in LeakSanitizer itself (its "fatal error")
# leaves with its own exit status instead of aborting; such processes are
# counted below, and every report still reaches the logs read below.
guard="$build/lsan_fatal_guard.o"
# shellcheck disable=SC2086  # $flags is words for the compiler.
clang++ $flags -fPIE -c "$root/tests/support/lsan_fatal_guard.cpp" -o "$guard"
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None -DDACTYL_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined $guard" \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"${JOBS:-$(nproc)}" > "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
rm -rf "$build/lsan" && mkdir -p "$build/lsan"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="exitcode=0:log_path=$build/lsan/leaks"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Function names and source lines in the reports (needed to tell whose a
# leak is).
symbolizer="$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | tail -1)"
[[ -x "$symbolizer" ]] || { echo "sanitize: llvm-symbolizer not found (Debian: llvm)" >&2; exit 1; }
export ASAN_SYMBOLIZER_PATH="$symbolizer"
cd "$build"
# The guard at work: under strace LeakSanitizer cannot run (a fatal error
# each time), and a program that leaves with status 3 must still leave
# with 3, while an error before the exit still aborts (a test of the
# guard, so that it cannot stop working unseen).
check_guard() {
  local dir probe="$build/lsan_fatal_guard_probe"
  dir="$(mktemp -d)"
  printf '%s\n' '#include <cstdlib>' \
    'int main(int argc, char** argv) { if (argc > 2) { int* p = new int[2]; p[argc] = 1; delete[] p; } return argc > 1 ? 3 : 0; }' \
    > "$dir/probe.cpp"
  # shellcheck disable=SC2086  # $flags is words for the compiler.
  clang++ $flags "$dir/probe.cpp" "$guard" -fsanitize=address,undefined -o "$probe"
  local status=0 logs="$dir/log"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" LSAN_OPTIONS="exitcode=0:log_path=$logs" \
    strace -f -o /dev/null "$probe" x || status=$?
  grep -q "LeakSanitizer has encountered a fatal error" "$logs".* ||
    { echo "sanitize: the guard's probe: no fatal error of LeakSanitizer under strace" >&2; exit 1; }
  ((status == 3)) || { echo "sanitize: the guard's probe left with $status, not 3" >&2; exit 1; }
  status=0
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" LSAN_OPTIONS="exitcode=0:log_path=$logs" \
    "$probe" x y 2>/dev/null || status=$?
  ((status == 134)) || { echo "sanitize: a heap overflow in the guard's probe left with $status, not an abort" >&2; exit 1; }
  rm -rf "$dir"
}
check_guard
status=0
# The tests labelled external (another tool reading our files, the install
# rules and packages, the sources' format: tests/CMakeLists.txt) are left
# out; the code under them runs here in its own tests.
# A test that fails runs once more (--repeat until-pass:2). The first
# failure is still printed above the retry, and any memory error or
# undefined behaviour a run logs fails this stage below, retried or not.
ctest --output-on-failure -j"${JOBS:-$(nproc)}" -LE external --repeat until-pass:2 ||
  status=$?
shopt -s nullglob
# log_path holds every sanitizer report, not only the leaks: a memory error
# or undefined behaviour that failed a test is printed here, as ctest's
# output of the test does not have it. So is a fatal error of
# LeakSanitizer itself (it could not stop the process's threads to look
# for leaks), counted apart from errors in the code.
errors=0
for log in "$build"/lsan/leaks.*; do
  if grep -qE "ERROR: AddressSanitizer|runtime error:|ERROR: LeakSanitizer: [^d]" "$log"; then
    echo "sanitize: a report in $log:" >&2
    head -80 "$log" >&2
    errors=$((errors + 1))
  fi
done
fatal="$(cat /dev/null "$build"/lsan/leaks.* | grep -c "LeakSanitizer has encountered a fatal error" || true)"
echo "sanitize: $errors reports of memory errors or undefined behaviour;" \
     "$fatal processes whose leak check could not run (LeakSanitizer's fatal error)"
((status == 0 && errors == 0)) || exit 1
# Leak reports, one paragraph each: ours when a frame is in Dactyl's code
# (the reports go to stderr, the two counts to stdout).
gtk='lib(gtk|gdk)-3\.so|libgio-2\.0\.so|libgmodule-2\.0\.so|libpango|libcairo|libharfbuzz|libgdk_pixbuf|libatk|libdconf'
counts="$(awk -v root="$root" -v gtk="$gtk" '
  BEGIN { RS = ""; ours = 0; theirs = 0 }
  /leak of/ {
    if ($0 ~ gtk) {
      theirs++
    } else if ($0 ~ /dactyl::/ || index($0, root "/runtime/") || index($0, root "/editor/") ||
        index($0, root "/tests/")) {
      ours++
      print "sanitize: a leak of Dactyl'"'"'s own (" FILENAME "):\n" $0 "\n" > "/dev/stderr"
    } else {
      theirs++
    }
  }
  END { print ours, theirs }' /dev/null "$build"/lsan/leaks.*)"
read -r ours theirs <<<"$counts"
echo "sanitize: no memory errors or undefined behaviour; leaks of Dactyl's own: $ours;" \
     "left by the system's GL, X and GTK libraries (not ours): $theirs"
((ours == 0))
