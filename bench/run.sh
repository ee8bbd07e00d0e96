#!/usr/bin/env bash
# Meshes the box at growing sizes (up to about a million cells) and prints the time per
# phase, the time of CGAL's Delaunay_triangulation_3 alone on as many points in the same
# run, their ratio, and the peak memory of the whole run.
# usage: [THREADS=N] bench/run.sh [BUILD_DIR] [SHARED_DIR] [H...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
shift $(( $# > 2 ? 2 : $# )) || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(0.05 0.025 0.0125 0.01)
cmake --build "$build" --target bench_box -j2 >/dev/null
for h in "${sizes[@]}"; do
  /usr/bin/time -f "peak memory: %M KB" "$build/bin/bench_box" "$shared/geometry/box/box.stl" --threads "${THREADS:-1}" "$h" 2>&1
done
