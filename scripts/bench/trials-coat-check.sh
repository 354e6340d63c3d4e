#!/usr/bin/env bash
# Issue 21's reported trials of the coat check (seed 004 §V-B), on a seed never tuned on (tuning used
# seeds 2 and 3), every core: 50 episodes on seed 1.
# Writes bench_results/trials_coat_check-seed1.{json,txt}; bench_results/trials_coat_check.md quotes them.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft trials --task coat-check --trials 50 --seed 1 \
  --json bench_results/trials_coat_check-seed1.json | tee bench_results/trials_coat_check-seed1.txt
