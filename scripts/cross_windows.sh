#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Windows on x86-64: cross-builds the runtime, the command-line tool, the
# player, the editor and the runtime's and collision library's tests with
# Debian's MinGW-w64 compilers (cmake/x86_64-w64-mingw32.cmake) against
# dependencies built from Debian's own source packages
# (scripts/windows/build_deps.sh), and runs them under Wine:
#   - the tests (those that cannot work on Windows are left out, and counted);
#   - `dactyl check`, `spell` (also --keys) and `release suggest --all` on the
#     bundled alphabet, compared byte for byte with a native Linux build;
#   - the same alphabet copied into a folder whose path has spaces and
#     non-ASCII letters, named with backslashes, and once more with CRLF
#     line ends: the same output again;
#   - `dactyl render --out` through the hidden-window headless context under
#     Xvfb, compared loosely with the native PNG; the player and the editor
#     for a few frames under Xvfb (their screenshots in out/);
#   - the zip (scripts/windows/package_zip.sh), unpacked and run elsewhere.
#   bash scripts/cross_windows.sh
# Installs what is missing from scripts/debian-packages-windows.txt and the
# tests' npm data. WINDOWS_BUILD_DIR (default: build-windows) holds src/,
# prefix/, dactyl/ (the cross-build), native/ (the Linux reference,
# NATIVE_BUILD_DIR to use another), wineprefix/ and out/; JOBS (default: 2)
# the build's jobs (docs/platforms.md).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
top="${WINDOWS_BUILD_DIR:-$root/build-windows}"
jobs="${JOBS:-2}"
start=$SECONDS
stages=()
failed=0
NAME=cross_windows
# shellcheck source=scripts/cross_common.sh
source "$root/scripts/cross_common.sh"

say() { echo "cross_windows: $*"; }

install_packages() {
  local sudo="" missing=()
  [[ "$(id -u)" -ne 0 ]] && sudo="sudo"
  mapfile -t missing < <(missing_packages "$root/scripts/debian-packages-windows.txt")
  ((${#missing[@]})) || return 0
  say "installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

install_packages
install_test_data
stage_done "packages, test data"

WINDOWS_BUILD_DIR="$top" JOBS="$jobs" bash "$root/scripts/windows/build_deps.sh"
stage_done "dependencies (Debian sources)"
export DACTYL_WINDOWS_PREFIX="$top/prefix"

native="${NATIVE_BUILD_DIR:-$top/native}"
if [[ -n "${NATIVE_BUILD_DIR:-}" ]]; then
  cmake --build "$native" -j"$jobs" --target dactyl > "$top/native-build.log" 2>&1 ||
    { tail -40 "$top/native-build.log"; exit 1; }
else
  configure_and_build "$native" dactyl -- -DDACTYL_BUILD_TESTS=OFF
fi
stage_done "native build (dactyl)"

win="$top/dactyl"
configure_and_build "$win" dactyl dactyl-play dactyl-editor dactyl_runtime_tests \
  dactyl_collision_tests -- --toolchain "$root/cmake/x86_64-w64-mingw32.cmake"
stage_done "Windows cross-build"

# Every program is a 64-bit Windows one that needs no MinGW DLL.
exes=(runtime/apps/dactyl.exe runtime/apps/dactyl-play.exe editor/dactyl-editor.exe
  tests/dactyl_runtime_tests.exe tests/dactyl_collision_tests.exe)
for exe in "${exes[@]}"; do
  x86_64-w64-mingw32-objdump -f "$win/$exe" | grep -q 'file format pei-x86-64' ||
    { echo "cross_windows: $win/$exe is not a 64-bit Windows program" >&2; exit 1; }
  dlls="$(x86_64-w64-mingw32-objdump -p "$win/$exe" | sed -n 's/^\tDLL Name: //p' | sort -u |
    tr '\n' ' ')"
  if grep -Eiq 'libstdc|libgcc|libwinpthread' <<< "$dlls"; then
    echo "cross_windows: $exe needs a MinGW DLL: $dlls" >&2
    exit 1
  fi
done
say "dactyl.exe imports only system DLLs: $(x86_64-w64-mingw32-objdump -p "$win/runtime/apps/dactyl.exe" |
  sed -n 's/^\tDLL Name: //p' | sort -u | tr '\n' ' ')"

export WINEPREFIX="$top/wineprefix" WINEDEBUG=-all
wine=/usr/lib/wine/wine64
[[ -x "$wine" ]] || wine="$(command -v wine64 || command -v wine)"
if [[ ! -f "$WINEPREFIX/system.reg" ]]; then
  say "creating the Wine prefix $WINEPREFIX (once)"
  "$wine" wineboot -i > /dev/null 2>&1
fi
# Waits until this prefix's Wine server has ended: one started without a
# display (or on a display gone with its Xvfb) would be the next program's.
wine_idle() { "$(dirname "$wine")/wineserver" -w 2> /dev/null || true; }
wine_idle
stage_done "Wine prefix"

# run_tests PROGRAM FILTER: runs a test program under Wine, prints gtest's
# summary, and how many tests the filter left out.
run_tests() {
  local exe="$1" filter="$2" log="$top/out/$(basename "$1" .exe).log" all left
  all="$("$wine" "$exe" --gtest_list_tests | grep -c '^  ')"
  left="$("$wine" "$exe" --gtest_list_tests "--gtest_filter=$filter" | grep -c '^  ' || true)"
  say "$(basename "$exe"): $all tests in the Windows build, $((all - left)) of them left out here"
  if "$wine" "$exe" --gtest_brief=1 "--gtest_filter=$filter" > "$log" 2>&1; then
    say "$(basename "$exe"): $(grep -E '^\[  PASSED  \]' "$log")"
  else
    say "$(basename "$exe") failed ($log):" >&2
    grep -E '^\[  (FAILED|PASSED)  \]|Failure' "$log" | head -40 >&2
    failed=1
  fi
}

out="$top/out"
rm -rf "$out"
mkdir -p "$out"
# Left out under Wine, not passed (scripts/windows/excluded_tests.txt says
# which and why; docs/platforms.md).
excluded="$root/scripts/windows/excluded_tests.txt"
runtime_filter="$(grep -v '^#' "$excluded" | paste -sd: -)"
say "not built for Windows: $(grep -c '^#! ' "$excluded") runtime tests:"
sed -n 's/^#! /  /p' "$excluded"
run_tests "$win/tests/dactyl_runtime_tests.exe" "-$runtime_filter"
stage_done "runtime tests (Wine)"
run_tests "$win/tests/dactyl_collision_tests.exe" "*"
stage_done "collision tests (Wine)"

# Windows paths for Wine: Z: is the root of the Linux file system.
winpath() { printf 'Z:%s' "${1//\//\\}"; }

run_cli "$out/linux" international "$native/runtime/apps/dactyl"
run_cli "$out/windows" international "$wine" "$win/runtime/apps/dactyl.exe"
compare_outputs "$out/linux" "$out/windows" "bundled alphabet, under Wine as on Linux:"
stage_done "CLI, bundled alphabet"

# A folder with spaces and non-ASCII letters, named with backslashes, and
# the same alphabet with CRLF line ends in every text file.
odd="$top/tmp/Dactyl Ä/příklad"
rm -rf "$top/tmp"
mkdir -p "$odd"
cp -r "$root/alphabets/international" "$odd/lf"
cp -r "$root/alphabets/international" "$odd/crlf"
for f in "$odd/crlf"/*; do
  grep -Iq . "$f" && sed -i 's/\r*$/\r/' "$f"
done
say "CRLF line ends in $(grep -lc $'\r$' "$odd/crlf"/* | wc -l) of the $(ls "$odd/crlf" | wc -l) files of $odd/crlf"
# A text to spell, in a file with LF and in one with CRLF line ends.
printf 'Hello world\nDactyl spells\n' > "$odd/text lf.txt"
printf 'Hello world\r\nDactyl spells\r\n' > "$odd/text crlf.txt"
ALPHABET="$odd/lf" run_cli "$out/linux-odd" "$odd/lf" "$native/runtime/apps/dactyl"
run_one "$out/linux-odd" spell-file "$native/runtime/apps/dactyl" spell "$odd/lf" \
  --file "$odd/text lf.txt"
ALPHABET="$(winpath "$odd/lf")" run_cli "$out/windows-odd" "$(winpath "$odd/lf")" \
  "$wine" "$win/runtime/apps/dactyl.exe"
run_one "$out/windows-odd" spell-file "$wine" "$win/runtime/apps/dactyl.exe" spell \
  "$(winpath "$odd/lf")" --file "$(winpath "$odd/text lf.txt")"
compare_outputs "$out/linux-odd" "$out/windows-odd" \
  "path with spaces and non-ASCII letters, backslashes, under Wine as on Linux:"
ALPHABET="$(winpath "$odd/crlf")" run_cli "$out/windows-crlf" "$(winpath "$odd/crlf")" \
  "$wine" "$win/runtime/apps/dactyl.exe"
run_one "$out/windows-crlf" spell-file "$wine" "$win/runtime/apps/dactyl.exe" spell \
  "$(winpath "$odd/crlf")" --file "$(winpath "$odd/text crlf.txt")"
compare_outputs "$out/linux-odd" "$out/windows-crlf" "CRLF line ends, under Wine as LF on Linux:"
stage_done "CLI, odd paths and CRLF"

# Rendering and the windows, under Xvfb.
xvfb=(xvfb-run -a -s "-screen 0 1280x800x24")
wine_idle
if "${xvfb[@]}" "$wine" "$win/runtime/apps/dactyl.exe" render international "A" \
  --out "$(winpath "$out/render-windows.png")" > "$out/render-windows.log" 2>&1; then
  "$native/runtime/apps/dactyl" render international "A" --out "$out/render-linux.png" \
    > "$out/render-linux.log" 2>&1 || true
  python3 "$root/scripts/windows/compare_png.py" "$out/render-linux.png" \
    "$out/render-windows.png" || failed=1
else
  say "render under Wine and Xvfb failed ($out/render-windows.log)" >&2
  failed=1
fi
for prog in play editor; do
  args=(--alphabet "$(winpath "$root/alphabets/international")" --frames 30
    --screenshot "$(winpath "$out/$prog-windows.png")" HELLO)
  exe="$win/runtime/apps/dactyl-play.exe"
  if [[ "$prog" == editor ]]; then
    exe="$win/editor/dactyl-editor.exe"
    args=("$(winpath "$root/alphabets/international")" --frames 30
      --screenshot "$(winpath "$out/$prog-windows.png")")
  fi
  wine_idle
  if "${xvfb[@]}" "$wine" "$exe" "${args[@]}" > "$out/$prog-windows.log" 2>&1 &&
    [[ -s "$out/$prog-windows.png" ]]; then
    say "dactyl-$prog.exe ran 30 frames under Wine and Xvfb: $out/$prog-windows.png"
  else
    say "dactyl-$prog.exe under Wine and Xvfb failed ($out/$prog-windows.log)" >&2
    failed=1
  fi
done
stage_done "render, player, editor (Xvfb)"

wine_idle
WINDOWS_BUILD_DIR="$top" bash "$root/scripts/windows/package_zip.sh" || failed=1
stage_done "zip"

say "stages"
printf '  %s\n' "${stages[@]}"
say "$((SECONDS - start)) s in all"
exit "$failed"
