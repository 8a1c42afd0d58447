#!/usr/bin/env bash
# bench_scaling.sh — the scaling benchmark of docs/performance.md: time a step and memory of the
# rod impact from 1e3 to 1e6 particles (one thread), its CSV, and the figures drawn by csph plot.
#
# Usage: bench_scaling.sh [OUT_DIR [extra csph bench options…]]
#   OUT_DIR  where scaling.csv and the figures go [runs/scaling]
# e.g. bench_scaling.sh runs/scaling_wendland --set 'kernel.type="wendland_c2"'
#
# csph plot reads a study table (DIR/study.csv): the CSV is copied there, and its log10 columns
# give log-log axes (the slope of a line is the exponent the benchmark prints).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/scaling}
shift || true
mkdir -p "$out"
OMP_NUM_THREADS=1 ./build/csph bench configs/rod_impact.json --scaling --threads 1 --csv "$out/scaling.csv" "$@" |
  tee "$out/scaling.txt"
cp "$out/scaling.csv" "$out/study.csv"
./build/csph plot --study "$out" --x log10_particles --y log10_ms_per_step \
  --ylabel "log10 (ms a step)" --title "rod impact, ring kernel, one thread: time a step against N" \
  --out "$out/scaling_time.png"
./build/csph plot --study "$out" --x log10_particles --y log10_bytes \
  --ylabel "log10 (bytes accounted)" --title "rod impact: memory against N" --out "$out/scaling_memory.png"
