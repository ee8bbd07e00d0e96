#!/usr/bin/env bash
# test.sh -- configure, build and run all tests (the command given in the README).
# Run from anywhere; works in the package root, with the shared directory at ../shared.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPDM3_SHARED_DIR="$(pwd)/../shared" && cmake --build build -j2 && ctest --test-dir build --output-on-failure --no-tests=error
