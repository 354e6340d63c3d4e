#!/usr/bin/env bash
# The ICP suite: rigid ICP 10k vertices x 30 iterations against PCL and Embree ICP, and fast sweeping.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench icp --repetitions 3 --cpus 0,1 --json bench_results/icp-2core-quiet.json
