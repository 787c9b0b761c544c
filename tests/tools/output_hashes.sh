#!/usr/bin/env bash
# What users get, pinned byte for byte (issue 13 item 5): the analysis JSON and the blends (BVH and
# GLB) of the shared pairs and the built-in demo, hashed with SHA-256 and compared with
# tests/tools/output_hashes.txt. The expected hashes were taken from main just before the layer
# move was merged (commit 35dbe6d, flat core/) and all 19 match after it (commit 2ed41e8); a
# refactoring must leave them alone, and a change of behaviour that is meant must regenerate
# them (--write) and say so in its commit.
#
#   output_hashes.sh KOSEI_CLI DATA_DIR [--write]
#
# Inputs are named data/... (the JSON records the paths it was given). Exit 0 when every hash matches, 1 with the differing outputs listed, 2
# for bad arguments; with CI=true a missing data file fails, otherwise it skips (77).
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ] || { [ $# -eq 3 ] && [ "$3" != --write ]; }; then
  echo "usage: $0 KOSEI_CLI DATA_DIR [--write]" >&2
  exit 2
fi
cli="$(realpath "$1")"
data="$2"
write="${3:-}"
expected="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/output_hashes.txt"

salsa=(data/cmu-salsa/60_10_scaled.bvh data/cmu-salsa/61_10_scaled.bvh)
walks=(data/bandai-styles/dataset-2_walk_normal_001.bvh data/bandai-styles/dataset-2_walk_feminine_001.bvh
       data/bandai-styles/dataset-2_walk_masculine_001.bvh)
waves=(data/bandai-styles/wave-both-hands/dataset-2_wave-both-hands_normal_020.bvh
       data/bandai-styles/wave-both-hands/dataset-2_wave-both-hands_normal_026.bvh)
for f in "${salsa[@]}" "${walks[@]}" "${waves[@]}"; do
  if [ ! -f "$data/${f#data/}" ]; then
    echo "missing shared data file: $data/${f#data/}" >&2
    [ "${CI:-}" = true ] && exit 1
    exit 77
  fi
done

# Everything happens in a temporary folder holding a link "data" to DATA_DIR, so the paths the
# JSON records are the same on every machine and nothing is written next to the shared data.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ln -s "$(realpath "$data")" "$work/data"
mkdir "$work/out"
cd "$work"
out="$work/out"
o=out

run() {  # run NAME ARGS...: kosei-cli ARGS, its standard output kept as NAME
  local name="$1"
  shift
  "$cli" "$@" >"$out/$name" 2>"$out/$name.stderr" || {
    echo "kosei-cli $* failed:" >&2
    cat "$out/$name.stderr" >&2
    exit 1
  }
}

run demo1.log demo -o "$o/demo1" --seed 1
run demo7.log demo -o "$o/demo7" --seed 7 --noise-mm 3
demo1=("$o/demo1/performer-a.bvh" "$o/demo1/performer-b.bvh")
demo7=("$o/demo7/performer-a.bvh" "$o/demo7/performer-b.bvh")

run salsa.json analyse "${salsa[@]}"
run salsa-all.json analyse "${salsa[@]}" --effector all --per-part
run walks.json analyse "${walks[@]}"
run waves.json analyse "${waves[@]}" --mirror 1 --segments 8
run demo1.json analyse "${demo1[@]}"
run demo7.json analyse "${demo7[@]}" --alpha 0.2

run salsa-blend.summary blend "${salsa[@]}" -o "$o/salsa-blend.bvh"
run salsa-blend-glb.summary blend "${salsa[@]}" --stop-time 0.3 --stop-pose 0.7 --style 1.2 \
  -o "$o/salsa-blend.glb"
run salsa-raw.summary blend "${salsa[@]}" --style 0.25 --no-contact-cleanup -o "$o/salsa-raw.bvh"
run walks-blend.summary blend "${walks[@]}" --style-gain 1.5 -o "$o/walks-blend.glb"
run waves-blend.summary blend "${waves[@]}" --stop-time 1 --stop-pose 0 -o "$o/waves-blend.bvh"
run demo1-blend.summary blend "${demo1[@]}" -o "$o/demo1-blend.glb"
run demo7-blend.summary blend "${demo7[@]}" --style 0.8 -o "$o/demo7-blend.bvh"

# The summaries carry timings; the stderr logs carry nothing pinned. Everything else is hashed.
actual="$out/hashes.txt"
(cd "$out" && sha256sum demo1/*.bvh demo1/demo-truth.json demo7/*.bvh demo7/demo-truth.json \
   ./*.json ./*.bvh ./*.glb) >"$actual"

if [ "$write" = --write ]; then
  cp "$actual" "$expected"
  echo "wrote $(wc -l <"$expected") hashes to $expected"
  exit 0
fi
if ! diff -u "$expected" "$actual"; then
  echo "outputs differ from $expected (lines with - expected, + now)" >&2
  exit 1
fi
echo "all $(wc -l <"$actual") outputs byte-identical to $expected"
