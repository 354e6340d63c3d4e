#!/usr/bin/env bash
# Prints the machine a benchmark ran on, as Markdown: CPU, SIMD flags, cores, memory, compiler and the
# versions of the libraries weft's numbers depend on. bench_results/ keeps one beside each baseline.
set -euo pipefail

cpu=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
flags=$(grep -m1 '^flags' /proc/cpuinfo | tr ' ' '\n' | grep -E '^(sse4_2|avx|avx2|fma|avx512f|avx512bw|avx512dq|avx512vl|avx512_vnni|avx512_bf16)$' | tr '\n' ' ')
version() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo "not installed"; }

cat <<EOT
| what | value |
|---|---|
| date | $(date -u +%Y-%m-%dT%H:%MZ) |
| CPU | ${cpu} |
| SIMD flags | ${flags} |
| cores (nproc) | $(nproc) |
| memory | $(free -g | awk '/^Mem:/ {print $2 " GiB"}') |
| caches | L1d $(getconf LEVEL1_DCACHE_SIZE) B, L2 $(getconf LEVEL2_CACHE_SIZE) B, L3 $(getconf LEVEL3_CACHE_SIZE) B (as the VM reports them) |
| kernel | $(uname -r) |
| compiler | $(g++ --version | head -n 1) |
| OpenCV | $(version libopencv-dev) |
| PCL | $(version libpcl-dev) |
| POCL | $(version pocl-opencl-icd) |
| Embree | $(version libembree-dev) |
| xsimd | $(version libxsimd-dev) |
| Google Benchmark | $(version libbenchmark-dev) |
EOT
