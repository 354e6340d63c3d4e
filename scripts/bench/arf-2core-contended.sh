#!/usr/bin/env bash
# ARF traversal (simd, dense and one view) against cv::ml::RTrees on the same forest, unpinned.
# The committed file holds aggregates only, hence --benchmark_report_aggregates_only.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft_benchmarks --benchmark_filter='^arf/(simd|opencv_rtrees)/' --benchmark_min_time=0.05 --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_out=bench_results/arf-2core-contended.json --benchmark_out_format=json
