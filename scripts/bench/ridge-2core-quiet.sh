#!/usr/bin/env bash
# The ridge filter in every backend at pyramid levels 0 and 1, against OpenCV's Gaussian and RidgeDetectionFilter.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench ridge --repetitions 5 --min-time 0.2 --cpus 0,1 --json bench_results/ridge-2core-quiet.json
