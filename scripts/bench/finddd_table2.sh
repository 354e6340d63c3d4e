#!/usr/bin/env bash
# Seed 000's Table 2: dense FINDDD (o = 13, 41) in every backend, PCL FPFH-OMP and SHOT-OMP; then the table.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft bench finddd --repetitions 3 --cpus 0,1 --json bench_results/finddd_table2.json
scripts/finddd_table2.py bench_results/finddd_table2.json > bench_results/finddd_table2.md
