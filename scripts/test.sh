#!/usr/bin/env bash
# test.sh -- configure, build and run all tests (the command given in the README), then
# build the manual (target doc).
# Run from anywhere; works in the package root, with the shared directory at ../shared.
set -euo pipefail
cd "$(dirname "$0")/.."

# One command per line: under `set -e` a failure inside an `a && b` list that is not its
# last command would not stop the script.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPDM3_SHARED_DIR="$(pwd)/../shared"
cmake --build build -j2
ctest --test-dir build --output-on-failure --no-tests=error
# the manual (doxygen, build/doc/html): any doxygen warning fails it, as does a missing doxygen
cmake --build build --target doc
