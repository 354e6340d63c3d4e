#!/usr/bin/env bash
# The fast-sweeping distance field (128^3 grid, 20k triangles) on 1 and 2 threads.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench icp --filter fast_sweeping --repetitions 5 --min-time 0.2 --cpus 0,1 --json bench_results/fast-sweeping-2core-quiet.json
