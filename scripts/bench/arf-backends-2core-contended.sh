#!/usr/bin/env bash
# Dense ARF traversal in the reference, simd and OpenCL backends, unpinned.
# The run's command was not recorded: the filter selects the file's four benchmarks, the min-time is
# that of arf-2core-contended.json, and the file holds aggregates only.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft_benchmarks --benchmark_filter='^arf/(reference|simd|opencl)/320x240/trees:100/depth:20/threads:' --benchmark_min_time=0.05 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_out=bench_results/arf-backends-2core-contended.json \
  --benchmark_out_format=json
