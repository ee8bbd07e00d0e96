#!/usr/bin/env bash
# A user's Delaunay triangulation of N random points in the box, meshed through
# polyhedral_dual_mesh_3(surface, dt): its copy adopted as the sites' triangulation, against
# the same points triangulated anew, in the same run (the meshes must be equal), with the
# peak memory of the whole run.
# usage: [THREADS="1 2"] bench/given_triangulation.sh [BUILD_DIR] [SHARED_DIR] [N...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
shift $(( $# > 2 ? 2 : $# )) || true
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(100000 1000000)
cmake --build "$build" --target bench_given_triangulation -j2 >/dev/null
for t in ${THREADS:-1 2}; do
  /usr/bin/time -f "peak memory: %M KB" "$build/bin/bench_given_triangulation" "$shared/geometry/box/box.stl" \
    --threads "$t" "${counts[@]}" 2>&1
done
