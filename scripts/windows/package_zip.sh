#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Windows zip: dactyl-VERSION-windows-x86_64.zip in build-windows/, one
# folder holding dactyl.exe, dactyl-play.exe and dactyl-editor.exe (static:
# no DLL beside them), alphabets/ and assets/ (the programs find their data
# beside themselves, runtime/src/io/data_paths.cpp), LICENSE and a
# README.txt. As its check, unpacks the zip into a temporary folder and
# runs `dactyl.exe check international` from another folder under Wine.
#   bash scripts/windows/package_zip.sh      (after scripts/cross_windows.sh)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
top="${WINDOWS_BUILD_DIR:-$root/build-windows}"
win="$top/dactyl"
version="$(sed -n 's/^project(Dactyl VERSION \([0-9.]*\).*/\1/p' "$root/CMakeLists.txt")"
name="dactyl-$version-windows-x86_64"
stage="$top/zip/$name"
zip_file="$top/$name.zip"

rm -rf "$top/zip" "$zip_file"
mkdir -p "$stage"
for exe in runtime/apps/dactyl.exe runtime/apps/dactyl-play.exe editor/dactyl-editor.exe; do
  x86_64-w64-mingw32-strip -o "$stage/$(basename "$exe")" "$win/$exe"
done
# The data as the Linux install has it (CMakeLists.txt): no generators.
(cd "$root" && git -c core.quotePath=false ls-files -z alphabets assets |
  while IFS= read -r -d '' f; do
    [[ "$f" == */generator/* ]] && continue
    mkdir -p "$stage/$(dirname "$f")"
    cp "$f" "$stage/$f"
  done)
cp "$root/LICENSE" "$stage/LICENSE.txt"
sed 's/$/\r/' > "$stage/README.txt" << EOF
Dactyl $version for Windows (x86-64)

A 3D hand that fingerspells text. Unpack this folder anywhere; the programs
find alphabets\\ and assets\\ beside themselves.

  dactyl.exe check international
  dactyl.exe spell international "Hello world"
  dactyl.exe release suggest international --all
  dactyl.exe render international "Hello" --gif hello.gif
  dactyl-play.exe --alphabet international HELLO
  dactyl-editor.exe alphabets\\international

Paths may hold spaces and letters of any script. This build has no video
export (--video, MP4 and WebM need FFmpeg: export a GIF or PNG frames) and
no file chooser in the editor (type the path). Rendering needs OpenGL 3.3.
It was built with MinGW-w64 on Debian 12 and tested under Wine 8, not on
Windows itself (docs/platforms.md in the source).

Licence: MIT (LICENSE.txt).
EOF
(cd "$top/zip" && zip -qr -9 "$zip_file" "$name")
echo "package_zip: $zip_file ($(du -h "$zip_file" | cut -f1), $(unzip -l "$zip_file" | tail -1 |
  awk '{print $2}') files)"

# The check: unpacked elsewhere, run from yet another folder.
check="$top/tmp/zip check"
rm -rf "$check"
mkdir -p "$check/unpacked" "$check/elsewhere"
unzip -q "$zip_file" -d "$check/unpacked"
export WINEPREFIX="${WINEPREFIX:-$top/wineprefix}" WINEDEBUG=-all
wine=/usr/lib/wine/wine64
[[ -x "$wine" ]] || wine="$(command -v wine64 || command -v wine)"
exe="Z:${check//\//\\}\\unpacked\\$name\\dactyl.exe"
if (cd "$check/elsewhere" && "$wine" "$exe" check international > ../check.txt 2>&1) &&
  grep -q "unpacked.$name.alphabets.international: .*26 of 26 letters loaded" "$check/check.txt"
then
  echo "package_zip: the unpacked dactyl.exe, run from another folder, checks its own alphabet:"
  sed 's/^/  /' "$check/check.txt"
else
  echo "package_zip: the unpacked dactyl.exe failed its check:" >&2
  cat "$check/check.txt" >&2
  exit 1
fi
