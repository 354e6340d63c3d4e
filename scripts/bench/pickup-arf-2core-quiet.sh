#!/usr/bin/env bash
# ARF traversal (dense 320x240, one view) against cv::ml::RTrees, and the simd pick-up grasp selection.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench all --filter '^pile_grasp_point/simd|^arf/(simd|opencv_rtrees)' --repetitions 3 --min-time 0.1 --cpus 0,1 --json bench_results/pickup-arf-2core-quiet.json
