# SPDX-License-Identifier: MIT
# What the cross-build scripts share (scripts/cross_arm64.sh,
# scripts/cross_windows.sh), sourced after they set root, jobs, NAME (for
# messages) and stages=(): timing the stages, the tests' npm data, one
# CMake build, and running a command for comparison.

stage_start=$SECONDS

stage_done() {
  stages+=("$(printf '%-34s %4d s' "$1" $((SECONDS - stage_start)))")
  stage_start=$SECONDS
}

# missing_packages LIST: the packages of LIST (one a line, # comments) that
# dpkg does not have installed, one a line.
missing_packages() {
  local pkg
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2> /dev/null | grep -q "install ok installed" ||
      echo "$pkg"
  done < "$1"
}

# The skin loader's tests read the rigged WebXR hand, an npm package
# (tests/js/package-lock.json), as scripts/setup.sh test installs it.
install_test_data() {
  local js="$root/tests/js"
  if [[ ! -f "$js/node_modules/.package-lock.json" ||
        "$js/package-lock.json" -nt "$js/node_modules/.package-lock.json" ]]; then
    command -v npm > /dev/null ||
      { echo "$NAME: the runtime's tests need npm for tests/js (Node.js 20)" >&2; exit 1; }
    npm ci --prefix "$js" --no-audit --no-fund --loglevel=error
  fi
}

# configure_and_build DIR TARGET... [-- CMAKE_ARGS...]: a Release build
# without the benchmarks; logs in DIR.
configure_and_build() {
  local dir="$1" targets=() args=()
  shift
  while (($#)) && [[ "$1" != -- ]]; do targets+=("$1"); shift; done
  (($#)) && shift
  args=("$@")
  mkdir -p "$dir"
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DDACTYL_BUILD_BENCHMARKS=OFF \
    "${args[@]}" > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
  cmake --build "$dir" -j"$jobs" --target "${targets[@]}" > "$dir/build.log" 2>&1 ||
    { tail -40 "$dir/build.log"; exit 1; }
}

# run_one OUT_DIR NAME COMMAND...: the command's standard output and exit
# status in NAME.txt, its standard error in NAME.err without the progress
# lines, which come after a second of work and so depend on the speed (as
# does the one time measured, masked in NAME.txt). With ALPHABET set, that
# path is masked too, as "(alphabet)".
run_one() {
  local out="$1" name="$2" status
  shift 2
  "$@" > "$out/$name.stdout" 2> "$out/$name.stderr" && status=0 || status=$?
  # release suggest ends with its own wall-clock time, "checked in 0.15 s".
  sed -E 's/checked in [0-9.]+ s$/checked in (seconds) s/' "$out/$name.stdout" |
    mask_alphabet > "$out/$name.txt"
  echo "exit status $status" >> "$out/$name.txt"
  grep -Ev '^[a-z ]+ [0-9]+/[0-9]+$' "$out/$name.stderr" | mask_alphabet > "$out/$name.err" ||
    true
}

mask_alphabet() {
  ALPHABET="${ALPHABET:-}" perl -pe 's/\Q$ENV{ALPHABET}\E/(alphabet)/g if $ENV{ALPHABET} ne ""'
}

# run_cli OUT_DIR ALPHABET RUNNER...: the compared commands.
run_cli() {
  local out="$1" alphabet="$2"
  shift 2
  mkdir -p "$out"
  run_one "$out" check "$@" check "$alphabet"
  run_one "$out" spell "$@" spell "$alphabet" "Hello world"
  run_one "$out" spell-keys "$@" spell "$alphabet" "Hello world" --keys
  run_one "$out" release-suggest-all "$@" release suggest "$alphabet" --all
}

# compare_outputs REFERENCE_DIR OTHER_DIR WHAT: each of run_cli's files in
# OTHER_DIR against REFERENCE_DIR's, byte for byte; a difference goes to
# OTHER_DIR/NAME.diff and sets failed=1.
compare_outputs() {
  local file name
  for file in "$1"/*.txt "$1"/*.err; do
    name="$(basename "$file")"
    if diff -u "$file" "$2/$name" > "$2/$name.diff"; then
      echo "$NAME: $name: $3 the same ($(wc -l < "$file") lines)"
      rm "$2/$name.diff"
    else
      echo "$NAME: $name: $3 differs ($2/$name.diff):" >&2
      head -40 "$2/$name.diff" >&2
      failed=1
    fi
  done
}
