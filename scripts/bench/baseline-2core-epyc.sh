#!/usr/bin/env bash
# Every suite (integral, normals, Zhang-Suen, FINDDD, render, cloth) pinned to CPUs 0,1: what make bench runs.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/describe_machine.sh > bench_results/baseline-2core-epyc.machine.md
build/release/bin/weft bench all --repetitions 5 --min-time 0.1 --cpus 0,1 --json bench_results/baseline-2core-epyc.json --chart bench_results/baseline-2core-epyc.speedups.png
