#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Windows build's dependencies, from Debian's own source packages: adds
# a deb-src entry for the suites of /etc/apt/sources.list.d/debian.sources
# (once), downloads each source package with `apt-get source` into
# build-windows/src and builds it with the MinGW-w64 toolchain
# (cmake/x86_64-w64-mingw32.cmake) into build-windows/prefix, as static
# libraries. A package already built (a stamp in prefix/stamps) is skipped.
#   bash scripts/windows/build_deps.sh
# Nothing else is fetched, and nothing lands in the source tree but
# build-windows/. WINDOWS_BUILD_DIR (default: build-windows) and JOBS
# (default: 2) as in scripts/cross_windows.sh.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
top="${WINDOWS_BUILD_DIR:-$root/build-windows}"
jobs="${JOBS:-2}"
src="$top/src"
prefix="$top/prefix"
toolchain="$root/cmake/x86_64-w64-mingw32.cmake"
host=x86_64-w64-mingw32
export DACTYL_WINDOWS_PREFIX="$prefix"
mkdir -p "$src/download" "$prefix/stamps" "$prefix/lib/pkgconfig" "$prefix/include"

say() { echo "windows deps: $*"; }

# The deb-src entry: the same URIs and suites as the deb822 entries apt
# already has, in a file of its own.
add_deb_src() {
  local list=/etc/apt/sources.list.d/dactyl-windows-src.sources sudo=""
  [[ "$(id -u)" -ne 0 ]] && sudo="sudo"
  grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ && return 0
  say "adding $list (deb-src for the suites of debian.sources)"
  awk '/^Types:/ { print "Types: deb-src"; next } /^#/ { next } { print }' \
    /etc/apt/sources.list.d/debian.sources | $sudo tee "$list" > /dev/null
  $sudo apt-get update -qq
}

# unpack PACKAGE: the source tree of PACKAGE in $src/PACKAGE (Debian's
# patches applied). Prints the tree's path.
unpack() {
  local pkg="$1" dsc dir
  if ! ls "$src/download/${pkg}"_*.dsc > /dev/null 2>&1; then
    (cd "$src/download" && apt-get source --download-only -qq "$pkg" > "$src/$pkg.fetch.log" 2>&1) ||
      say "$pkg: apt-get source did not fetch every file ($src/$pkg.fetch.log)" >&2
  fi
  dsc="$(ls "$src/download/${pkg}"_*.dsc | head -1)"
  dir="$src/$pkg"
  rm -rf "$dir"
  if ! dpkg-source --no-check -x "$dsc" "$dir" > "$src/$pkg.unpack.log" 2>&1; then
    # The mirror may lack a debian.tar.xz (libepoxy's, in December 2026):
    # then the upstream tarball alone, and the script says so.
    local orig
    orig="$(ls "$src/download/${pkg}"_*.orig.tar.* | head -1)"
    say "$pkg: Debian's packaging is missing; building the upstream tarball $(basename "$orig")" >&2
    mkdir -p "$dir"
    tar -xf "$orig" -C "$dir" --strip-components=1
  fi
  echo "$dir"
}

cmake_build() {
  local dir="$1"
  shift
  cmake -S "$dir" -B "$dir/build-mingw" --toolchain "$toolchain" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib -DBUILD_SHARED_LIBS=OFF \
    -DBUILD_TESTING=OFF "$@" > "$dir/configure.log" 2>&1 ||
    { tail -30 "$dir/configure.log"; return 1; }
  cmake --build "$dir/build-mingw" -j"$jobs" > "$dir/build.log" 2>&1 ||
    { tail -30 "$dir/build.log"; return 1; }
  cmake --install "$dir/build-mingw" > "$dir/install.log" 2>&1
}

build_tinyxml2() { cmake_build "$1" -Dtinyxml2_BUILD_TESTING=OFF; }
build_nlohmann-json3() { cmake_build "$1" -DJSON_BuildTests=OFF; }
build_glm() { cmake_build "$1" -DGLM_TEST_ENABLE=OFF; }
build_tinyobjloader() { cmake_build "$1" -DTINYOBJLOADER_BUILD_TEST_LOADER=OFF; }
build_googletest() { cmake_build "$1" -Dgtest_force_shared_crt=ON; }
build_glfw3() {
  cmake_build "$1" -DGLFW_BUILD_EXAMPLES=OFF -DGLFW_BUILD_TESTS=OFF -DGLFW_BUILD_DOCS=OFF
}
build_utf8proc() {
  cmake_build "$1" -DUTF8PROC_ENABLE_TESTING=OFF
  # The static library's users must not ask for __declspec(dllimport).
  sed -i '/^Cflags:/ s/$/ -DUTF8PROC_STATIC/' "$prefix/lib/pkgconfig/libutf8proc.pc"
}

build_libepoxy() {
  local dir="$1" cross="$top/meson-cross.txt"
  cat > "$cross" << EOF
[binaries]
c = '$host-gcc-posix'
cpp = '$host-g++-posix'
ar = '$host-ar'
strip = '$host-strip'
windres = '$host-windres'
pkg-config = 'pkg-config'

[host_machine]
system = 'windows'
cpu_family = 'x86_64'
cpu = 'x86_64'
endian = 'little'
EOF
  meson setup "$dir/build-mingw" "$dir" --cross-file "$cross" --prefix "$prefix" \
    --libdir lib --buildtype release -Ddefault_library=static -Degl=no -Dglx=no -Dx11=false \
    -Dtests=false -Ddocs=false > "$dir/configure.log" 2>&1 ||
    { tail -30 "$dir/configure.log"; return 1; }
  ninja -C "$dir/build-mingw" -j"$jobs" install > "$dir/build.log" 2>&1 ||
    { tail -30 "$dir/build.log"; return 1; }
}

# giflib's Makefile builds a shared library and utilities too: the library's
# sources alone, as its Makefile lists them.
build_giflib() {
  local dir="$1" objs=() f
  for f in dgif_lib egif_lib gifalloc gif_err gif_font gif_hash openbsd-reallocarray quantize; do
    "$host-gcc-posix" -O2 -c "$dir/$f.c" -o "$dir/$f.o" 2>> "$dir/build.log"
    objs+=("$dir/$f.o")
  done
  "$host-ar" rcs "$prefix/lib/libgif.a" "${objs[@]}"
  install -m 0644 "$dir/gif_lib.h" "$prefix/include/"
}

# Debian's stb Makefile (its own patch) builds libstb with the
# implementations; headers under include/stb, as Debian installs them.
build_libstb() {
  local dir="$1"
  make -C "$dir" -j"$jobs" CC="$host-gcc-posix" AR="$host-ar" CFLAGS=-O2 MULTIARCH=- libstb.a \
    stb.pc > "$dir/build.log" 2>&1 || { tail -30 "$dir/build.log"; return 1; }
  make -C "$dir" PREFIX="$prefix" LIBDIR=lib install-static install-header \
    > "$dir/install.log" 2>&1
}

# Debian's imgui Makefile (its own patch) wants SDL2 and FreeType: the core
# and the two backends Dactyl uses, compiled here as that Makefile does
# (Debian's stb for rect_pack and truetype), into libimgui.a and imgui.pc.
build_imgui() {
  local dir="$1" objs=() f version
  for f in imgui imgui_draw imgui_tables imgui_widgets imgui_demo \
    backends/imgui_impl_glfw backends/imgui_impl_opengl3; do
    "$host-g++-posix" -O2 -std=c++17 -I"$dir" -I"$prefix/include" \
      -DIMGUI_DISABLE_STB_RECT_PACK_IMPLEMENTATION \
      -DIMGUI_STB_RECT_PACK_FILENAME='<stb/stb_rect_pack.h>' \
      -DIMGUI_DISABLE_STB_TRUETYPE_IMPLEMENTATION \
      -DIMGUI_STB_TRUETYPE_FILENAME='<stb/stb_truetype.h>' \
      -c "$dir/$f.cpp" -o "$dir/${f//\//_}.o" 2>> "$dir/build.log"
    objs+=("$dir/${f//\//_}.o")
  done
  "$host-ar" rcs "$prefix/lib/libimgui.a" "${objs[@]}"
  mkdir -p "$prefix/include/imgui/backends"
  install -m 0644 "$dir"/*.h "$prefix/include/imgui/"
  install -m 0644 "$dir"/backends/*.h "$prefix/include/imgui/backends/"
  version="$(sed -n 's/^#define IMGUI_VERSION *"\(.*\)"/\1/p' "$dir/imgui.h")"
  sed "s|@prefix@|$prefix|; s|@libdir@|lib|; s|@includedir@|include/imgui|; s|@version@|$version|" \
    "$dir/imgui.pc.in" > "$prefix/lib/pkgconfig/imgui.pc"
  # imm32 for the backends' input method; GLFW comes from its own .pc.
  sed -i 's/^Libs.private:.*/Libs.private: -lglfw3 -lgdi32 -limm32/' "$prefix/lib/pkgconfig/imgui.pc"
}

add_deb_src
start=$SECONDS
# stb before imgui (imgui uses Debian's stb), glfw3 before imgui.
packages=(tinyxml2 nlohmann-json3 glm tinyobjloader utf8proc libstb giflib libepoxy glfw3 imgui
  googletest)
for pkg in "${packages[@]}"; do
  if [[ -f "$prefix/stamps/$pkg" ]]; then
    say "$pkg: already built ($(cat "$prefix/stamps/$pkg"))"
    continue
  fi
  t=$SECONDS
  dir="$(unpack "$pkg")"
  "build_$pkg" "$dir" || { say "$pkg: the build failed" >&2; exit 1; }
  version="$(basename "$(ls "$src/download/${pkg}"_*.dsc | head -1)" .dsc)"
  echo "${version#"${pkg}"_}" > "$prefix/stamps/$pkg"
  say "$pkg $(cat "$prefix/stamps/$pkg"): built in $((SECONDS - t)) s"
done
say "done in $((SECONDS - start)) s ($prefix)"
