#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One command for everything Dactyl needs on Debian 12:
#   bash scripts/setup.sh run    install what is missing, build, and start
#                                Dactyl on the bundled alphabet
#   bash scripts/setup.sh test   install what is missing, build, and run the
#                                whole test suite through ctest
# Packages come from Debian (scripts/debian-packages.txt); the test suite's
# JavaScript checks of the glTF export (the Khronos validator, three.js,
# playwright-core driving Debian's Chromium) and the rigged hand the skin
# loader's tests read (@webxr-input-profiles/assets) come from the npm registry at
# the versions in tests/js/package-lock.json, installed by `npm ci` for
# `test` only. Nothing is downloaded at configure time. BUILD_DIR (default:
# build) names the build folder; DACTYL_CTEST_ARGS adds arguments to ctest
# (CI gives -LE real_input: its sanitizer stage runs those tests).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
mode="${1:-}"
case "$mode" in
  run|test) ;;
  *) echo "usage: bash scripts/setup.sh run|test" >&2; exit 2 ;;
esac

install_missing() {
  local missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done < "$root/scripts/debian-packages.txt"
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    local sudo=""
    [[ "$(id -u)" -ne 0 ]] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

install_js() {
  if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    echo "setup: the tests need Node.js 20 or newer with npm (node and npm on PATH)" >&2
    exit 1
  fi
  local major
  major="$(node -p 'process.versions.node.split(".")[0]')"
  if ((major < 20)); then
    echo "setup: Node.js $major is too old for the glTF tests (playwright-core needs 20 or newer)" >&2
    exit 1
  fi
  local js="$root/tests/js"
  if [[ ! -f "$js/node_modules/.package-lock.json" ||
        "$js/package-lock.json" -nt "$js/node_modules/.package-lock.json" ]]; then
    echo "setup: installing the JavaScript test tools (npm ci in tests/js)"
    npm ci --prefix "$js" --no-audit --no-fund --loglevel=error
  fi
}

build_all() {
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j"$(nproc)"
}

install_missing
[[ "$mode" == test ]] && install_js
build_all
if [[ "$mode" == test ]]; then
  cd "$build"
  # shellcheck disable=SC2086  # DACTYL_CTEST_ARGS is words for ctest.
  ctest --output-on-failure -j"$(nproc)" ${DACTYL_CTEST_ARGS:-}
else
  dactyl="$build/runtime/apps/dactyl"
  "$dactyl" check "$root/alphabets/international"
  if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
    exec "$build/editor/dactyl-editor" "$root/alphabets/international"
  fi
  echo "setup: no display; run $build/editor/dactyl-editor on a desktop" \
       "(or under xvfb-run). Spelling from the command line instead:"
  "$dactyl" spell "$root/alphabets/international" "Hello, world."
fi
