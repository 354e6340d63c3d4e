#!/usr/bin/env bash
# The ridge filter and the whole pick-up grasp selection, unpinned.
# The committed file holds aggregates only, hence --benchmark_report_aggregates_only.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft_benchmarks --benchmark_filter='^ridge/|^pile_grasp_point/' --benchmark_repetitions=3 --benchmark_min_time=0.1 \
  --benchmark_report_aggregates_only=true --benchmark_out=bench_results/ridge-pickup-2core-contended.json --benchmark_out_format=json
