#!/usr/bin/env bash
# Fuzzes the readers of untrusted files (BVH, glTF/GLB) with libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer, seeded with the real captures in ../shared/data (cut to a few
# frames by fuzz_seeds, also converted to .glb and .gltf).
#   scripts/fuzz.sh [SECONDS]   build with clang, then run each target SECONDS (default 60)
# The corpus grows in $build/corpus and is reused by later runs; a crash leaves its input in
# $build/artifacts and makes the script fail. For a long run: scripts/fuzz.sh 3600.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="${KOSEI_FUZZ_BUILD_DIR:-$here/build-fuzz}"
data="${KOSEI_SHARED_DATA_DIR:-$here/../shared/data}"

CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DKOSEI_BUILD_FUZZ=ON -DKOSEI_BUILD_VIEWER=OFF -DKOSEI_BUILD_TESTS=OFF -DKOSEI_BUILD_BENCH=OFF \
  >/dev/null
cmake --build "$build" --target fuzz_bvh fuzz_gltf fuzz_seeds -j "${KOSEI_JOBS:-$(nproc)}"

mapfile -t captures < <(find "$data" -name '*.bvh' | sort)
if [ ${#captures[@]} -eq 0 ]; then
  echo "fuzz.sh: no .bvh files under $data for seeds" >&2
  exit 1
fi
mkdir -p "$build/seeds/bvh" "$build/seeds/gltf" "$build/corpus/bvh" "$build/corpus/gltf" \
  "$build/artifacts"
ASAN_OPTIONS=detect_leaks=0 "$build/fuzz/fuzz_seeds" "$build/seeds/bvh" "$build/seeds/gltf" \
  "${captures[@]}"

status=0
for target in bvh gltf; do
  log="$build/fuzz_$target.log"
  # Inputs up to 64 KB (a few hundred BVH frames), 10 s per input and 1 GB at most: a reader that
  # hangs or allocates without bound fails as surely as one that crashes.
  if ! "$build/fuzz/fuzz_$target" "$build/corpus/$target" "$build/seeds/$target" \
      -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=1024 \
      -artifact_prefix="$build/artifacts/$target-" -print_final_stats=1 >"$log" 2>&1; then
    status=1
    echo "fuzz.sh: fuzz_$target FAILED (input in $build/artifacts, log $log):" >&2
    grep -m 20 -E "ERROR|SUMMARY|==[0-9]+==|deadly|Test unit written" "$log" >&2 || tail -n 30 "$log" >&2
  fi
  runs=$(grep -oE "stat::number_of_executed_units: *[0-9]+" "$log" | grep -oE "[0-9]+$" || echo 0)
  corpus=$(find "$build/corpus/$target" -type f | wc -l)
  echo "fuzz.sh: fuzz_$target: $runs executions in ${seconds} s, corpus $corpus inputs"
done
exit "$status"
