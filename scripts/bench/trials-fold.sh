#!/usr/bin/env bash
# Issue 17's reported trials of fold-from-pile, on seeds never tuned on, every core: 60 episodes on seed 1,
# 60 on seed 7.
# Writes bench_results/trials_fold-seed{1,7}.{json,txt,png}; bench_results/trials_fold.md quotes them.
set -euo pipefail
cd "$(dirname "$0")/../.."
run() {
  build/release/bin/weft trials --task fold-from-pile --trials "$2" --seed "$1" \
    --json "bench_results/trials_fold-seed$1.json" --chart "bench_results/trials_fold-seed$1.png" \
    | tee "bench_results/trials_fold-seed$1.txt"
}
run 1 60
run 7 60
