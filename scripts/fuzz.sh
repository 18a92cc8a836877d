#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (clang, AddressSanitizer + UBSan) in
# build-fuzz/ and runs each for SECONDS (default 10), seeded from the real
# alphabet, the hand model and meshes, the malformed-file corpus and the
# saved crashers in tests/fuzz/corpus/. A crash stops with its input saved
# as build-fuzz/crash-*; add it to tests/data/malformed (with its expected
# message) or tests/fuzz/corpus/ once fixed. The fuzzers run as many at a
# time as there are cores (FUZZ_JOBS), each for the whole SECONDS.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-10}"
flags="-O1 -g -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
mkdir -p "$build"
CXX=clang++ cmake -S "$root" -B "$build" -DDACTYL_FUZZ=ON -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="$flags" > "$build/build.log" 2>&1 || { cat "$build/build.log"; exit 1; }
cmake --build "$build" -j"$(nproc)" >> "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }

seed() {  # seed TARGET FILES...: a fresh seed folder from the given files
  local dir="$build/seeds/$1"
  rm -rf "$dir" && mkdir -p "$dir"
  shift
  for f in "$@"; do [[ -f "$f" ]] && cp "$f" "$dir/"; done
  if [[ -d "$root/tests/fuzz/corpus/$(basename "$dir")" ]]; then
    cp "$root/tests/fuzz/corpus/$(basename "$dir")"/* "$dir/" 2>/dev/null || true
  fi
  echo "$dir"
}
shopt -s nullglob
m="$root/tests/data/malformed"
declare -A seeds=(
  [gesture]="$(seed gesture "$root"/alphabets/international/*.xml "$root"/tests/data/fixture/*.xml $m/gesture_*.xml)"
  [release_table]="$(seed release_table "$root"/alphabets/international/release.xml $m/release_*.xml)"
  [manifest]="$(seed manifest "$root"/alphabets/international/alphabet.json "$root"/tests/data/fixture/alphabet.json $m/manifest_*.json)"
  [hand_model]="$(seed hand_model "$root"/assets/hand/hand.json $m/hand_*.json)"
  [obj]="$(seed obj "$root"/assets/hand/*.obj)"
  [hand_map]="$(seed hand_map "$root"/assets/hand/*.map.json)"
  [landmarks]="$(seed landmarks "$root"/tests/data/landmarks/*.json)"
  [gltf_skin]="$(seed gltf_skin "$root"/assets/hand/skin.glb \
    "$root"/tests/js/node_modules/@webxr-input-profiles/assets/dist/profiles/generic-hand/*.glb)"
)
# fuzz TARGET: one fuzzer for SECONDS; what it found goes to
# $build/TARGET.summary (printed once its batch is done).
fuzz() {
  local target="$1" corpus="$build/corpus/$1" max_len=65536
  mkdir -p "$corpus"
  [[ "$target" == gltf_skin ]] && max_len=131072  # The WebXR hands are 94 kB.
  if ! (cd "$build" && "./tests/fuzz/${target}_fuzzer" -max_total_time="$seconds" \
          -max_len="$max_len" -rss_limit_mb=1024 -timeout=10 -print_final_stats=1 \
          "$corpus" "${seeds[$target]}" > "$build/$target.log" 2>&1); then
    { echo "fuzz: $target FAILED:"; tail -40 "$build/$target.log"; } > "$build/$target.summary"
    return 1
  fi
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|cov: " "$build/$target.log" \
    | tail -3 | sed "s/^/fuzz: $target: /" > "$build/$target.summary"
}
# As many fuzzers at once as the machine has cores (FUZZ_JOBS), each for
# SECONDS: each gets the same time as alone, the run takes a fraction.
status=0
targets=(gesture release_table manifest hand_model obj hand_map gltf_skin landmarks)
batch="${FUZZ_JOBS:-$(nproc)}"
for ((i = 0; i < ${#targets[@]}; i += batch)); do
  pids=()
  for target in "${targets[@]:i:batch}"; do
    echo "fuzz: $target for ${seconds}s"
    fuzz "$target" &
    pids+=($!)
  done
  for k in "${!pids[@]}"; do
    wait "${pids[$k]}" || status=1
    cat "$build/${targets[i + k]}.summary"
  done
done
exit $status
