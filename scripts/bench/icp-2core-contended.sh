#!/usr/bin/env bash
# The ICP suite (correspondences in every backend, PCL and Embree ICP, fast sweeping), one repetition, unpinned.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench icp --repetitions 1 --min-time 0.05 --json bench_results/icp-2core-contended.json
