#!/usr/bin/env bash
# Issue 16's no-slowdown check. Builds nothing: OLD is a build of the commit before the change (f98e578), NEW
# of main. (1) NEW on the committed baseline's 95 rows and on the suites of the newer committed JSONs, each
# compared with its file; (2) OLD then NEW on the 95 rows, compared; (3) the rows (2) flagged, OLD/NEW twice.
set -euo pipefail
OLD=${OLD:?set OLD to the bin/ folder of a build of f98e578}
NEW=${NEW:-build/release/bin}
OUT=${OUT:-/tmp/issue16}
ROWS="$(cat bench_results/issue16-no-slowdown/baseline-rows.regex)"
FLAGGED='(integral/simd/1280x960/planes:(1|13|41)/threads:(1|2)|zhang_suen/reference/640x480/(edges|silhouette)/threads:1|normals/simd/640x480/(covariance|average_3d_gradient)/threads:2|render/embree/640x480/triangles:50k/threads:2|finddd/reference/640x480/box:160x120/o:13/s:43/threads:1|integral/opencv/640x480/planes:(13|41)/threads:(1|2))(/real_time)?$'
run() { "$1/weft" bench all --filter "$2" --repetitions 5 --min-time 0.1 --cpus 0,1 --json "$3" > "$3.log" 2>&1; }
mkdir -p "$OUT"
run "$NEW" "$ROWS" "$OUT/new.json"
"$NEW/weft" bench ridge --repetitions 5 --min-time 0.2 --cpus 0,1 --json "$OUT/ridge.json"
"$NEW/weft" bench all --filter 'pile_grasp_point/' --repetitions 5 --min-time 0.2 --cpus 0,1 --json "$OUT/pickup.json"
"$NEW/weft" bench icp --repetitions 3 --cpus 0,1 --json "$OUT/icp.json"
for pair in baseline-2core-epyc:new ridge-2core-quiet:ridge pickup-2core-quiet:pickup icp-2core-quiet:icp fast-sweeping-2core-quiet:icp; do
  "$NEW/weft" compare "bench_results/${pair%%:*}.json" "$OUT/${pair##*:}.json" > "$OUT/committed-vs-new-${pair%%:*}.txt" || true
done
run "$OLD" "$ROWS" "$OUT/before.json"
run "$NEW" "$ROWS" "$OUT/after.json"
"$NEW/weft" compare "$OUT/before.json" "$OUT/after.json" > "$OUT/ab-before-vs-after.txt" || true
"$NEW/weft" compare bench_results/baseline-2core-epyc.json "$OUT/before.json" > "$OUT/baseline-vs-before.txt" || true
for round in 1 2; do
  run "$OLD" "$FLAGGED" "$OUT/before$round.json"
  run "$NEW" "$FLAGGED" "$OUT/after$round.json"
  "$NEW/weft" compare "$OUT/before$round.json" "$OUT/after$round.json" > "$OUT/ab-flagged-rows-round$round.txt" || true
done
