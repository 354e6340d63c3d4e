#!/usr/bin/env bash
# The whole pick-up grasp selection (seed 002 §III) on a 640x480 CloPeMa frame: simd on 1 and 2 threads, reference.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench all --filter 'pile_grasp_point/' --repetitions 5 --min-time 0.2 --cpus 0,1 --json bench_results/pickup-2core-quiet.json
