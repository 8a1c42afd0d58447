#!/usr/bin/env bash
# The main demo: the paper's rod impact (CSPH, paper resolution) into runs/rod_impact/, with PNG
# frames, history.csv, summary.json and the ParaView series frames.pvd, then its figures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/csph run configs/rod_impact.json --out runs/rod_impact --overwrite
./build/csph plot runs/rod_impact --y probe.left_mid.vz_mps --theory rod1d --out runs/rod_impact/velocity_mid.png
echo "outputs in runs/rod_impact/ (open runs/rod_impact/frames.pvd in ParaView)"
