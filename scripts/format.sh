#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The C++ sources against .clang-format (Google style, 100 columns):
#   bash scripts/format.sh         list the files clang-format would change
#                                  (status 1 when there are any; run by ctest)
#   bash scripts/format.sh --fix   reformat them in place
# Only files git knows are looked at, so build folders never are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
format="$(command -v clang-format-14 || command -v clang-format || true)"
if [[ -z "$format" ]]; then
  echo "format: clang-format is missing (bash scripts/setup.sh installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [[ "${1:-}" == "--fix" ]]; then
  "$format" -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! "$format" --dry-run -Werror "$f" > /dev/null 2>&1; then
    echo "format: $f differs from .clang-format (bash scripts/format.sh --fix)"
    bad=1
  fi
done
exit "$bad"
