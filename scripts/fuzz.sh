#!/usr/bin/env bash
# Fuzzes the scene reader with libFuzzer for SECONDS (default 60) under ASan/UBSan:
#   bash scripts/fuzz.sh [SECONDS]
# Installs clang if missing, builds build-fuzz/ (solver only, clang), runs `ctest -L fuzz`.
# A crash leaves its input as build-fuzz/tests/fuzz/crash-* (replay: csph_fuzz_scene FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --fuzz
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
      -DCSPH_FUZZ=ON -DCSPH_RENDER=OFF -DCSPH_TESTS=OFF -DCSPH_FUZZ_SECONDS="${1:-60}" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target csph_fuzz_scene
cd build-fuzz && ctest -L fuzz --output-on-failure
