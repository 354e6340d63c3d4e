#!/usr/bin/env bash
# pile-3 (seed 2) rendered faceted and smooth by the Embree Kinect model, and the renderer's build.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft_benchmarks --benchmark_filter=pile-3 --benchmark_repetitions=3 --benchmark_min_time=0.2 \
  --benchmark_out=bench_results/render-pile-2core-contended.json --benchmark_out_format=json
