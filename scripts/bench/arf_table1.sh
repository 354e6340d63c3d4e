#!/usr/bin/env bash
# Table I of seed 002 (ARF, single-view and random-view forests) on procedural and on hw_emul's hanging garments.
set -euo pipefail
cd "$(dirname "$0")/../.."
build/release/bin/weft arf evaluate --data synthetic --out bench_results/arf_table1.md
build/release/bin/weft arf evaluate --data hw_emul --train-instances 24 --test-instances 4 --threads 2 --out bench_results/arf_table1.md
