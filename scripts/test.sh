#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole default test suite (unit, case, cli,
# render). Long physics runs are opt-in: ctest --test-dir build -L long (needs -DCSPH_LONG_TESTS=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure
