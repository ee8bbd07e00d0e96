#!/usr/bin/env bash
# demo.sh -- build the tool, mesh cavityClipped, and validate the mesh with OpenFOAM
# (checkMesh, then a short icoFoam run). Output in demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPDM3_SHARED_DIR="$(pwd)/../shared"
cmake --build build -j2 --target polydual_mesh

rm -rf demo/cavityClipped demo/cavityClipped-ico
mkdir -p demo
build/bin/polydual_mesh ../shared/geometry/cavityClipped/cavityClipped.stl -o demo/cavityClipped --size 0.08
../shared/tools/foam-check.sh demo/cavityClipped
../shared/tools/foam-ico.sh demo/cavityClipped
