#!/usr/bin/env bash
# bench/large_surface.sh -- large and noisy surfaces, what a user waits for: UV spheres of
# 10^5 to 10^6 triangles (all their vertices cospherical) and noisy ones (vertices moved
# radially by up to 1e-3, as a scan), meshed by the tool end to end (wall time and peak
# memory of the whole command, /usr/bin/time) at the default size and, for the largest, at
# a quarter of it. Baseline, same run, same surface (bench_regions): TetGen's
# tetrahedralization of the surface, which the crust pipeline made for every model before,
# against the grid of boxes (Solid_shell_3) it uses now for a single solid; both locate the
# same 10^6 lattice points and must agree.
# A sphere in a box (the sphere a cavity of the cube [-3, 3]^3, as for external flow) is
# one solid too.
#   usage: [THREADS=2] [SPHERES="316x158 500x250 1000x500"] [NOISY="245x123 500x250"] [BOXED="316x158"] bench/large_surface.sh [BUILD_DIR]
# Every figure is measured in this run; nothing is stored.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
THREADS=${THREADS:-2}
SPHERES=${SPHERES:-"316x158 500x250 1000x500"}
NOISY=${NOISY:-"245x123 500x250"}
BOXED=${BOXED:-"316x158"}
cmake --build "$build" --target polydual_mesh bench_regions -j2 >/dev/null
work=$(mktemp -d /tmp/pdm3-bench-large.XXXXXX)
trap 'rm -rf "$work"' EXIT
hsphere=$(python3 -c "print(2 * 3 ** 0.5 / 20)")      # the default size: the bounding box's diagonal / 20

# run STL H: prints "cells wall_s peak_MB"
run() {
  rm -rf "$work/case"
  /usr/bin/time -f "%e %M" -o "$work/time" "$build/bin/polydual_mesh" "$1" -o "$work/case" --size "$2" \
      --threads "$THREADS" --binary > "$work/log" 2>&1 || { echo "FAILED: $1: $(tail -1 "$work/log")" >&2; exit 1; }
  local cells; cells=$(grep -o 'cells=[0-9]*' "$work/log" | head -1 | cut -d= -f2)
  read -r wall peak < "$work/time"
  echo "$cells $wall $((peak / 1024))"
}

printf "%-28s %10s %8s %9s %9s %10s %9s %8s %7s\n" surface triangles cells "wall_s" "peak_MB" "tetgen_s" "shell_s" "ratio" agree
for kind in smooth noisy boxed; do
  list=$SPHERES; noise=0; box=0
  if [ $kind = noisy ]; then list=$NOISY; noise=0.002; fi
  if [ $kind = boxed ]; then list=$BOXED; box=3; fi
  for uv in $list; do
    stl="$work/sphere-$kind-$uv.stl"
    tris=$(python3 "$here/../scripts/uv_sphere.py" "${uv%x*}" "${uv#*x}" "$stl" $noise $box)
    h=$hsphere
    if [ $kind = boxed ]; then h=$(python3 -c "print(3 * $hsphere)"); fi
    sizes="$h"
    if [ $kind = smooth ] && [ "$uv" = "${SPHERES##* }" ]; then sizes="$h $(python3 -c "print($h / 4)")"; fi
    read -r _ _ _ tg _ sh _ _ _ _ _ agree < <("$build/bin/bench_regions" "$stl" "$h" 100)
    for size in $sizes; do
      read -r cells wall peak < <(run "$stl" "$size")
      printf "%-28s %10s %8s %9s %9s %10.2f %9.2f %8.1f %7s\n" "$kind $uv H=$(printf %.3g "$size")" "$tris" "$cells" "$wall" "$peak" \
        "$tg" "$sh" "$(python3 -c "print($tg / max($sh, 1e-9))")" "$agree"
    done
  done
done
echo "tetgen_s, shell_s: finding the regions with TetGen's tetrahedralization of the surface, and with the grid"
echo "of boxes (agree: both then put the same 10^6 lattice points inside); wall_s and peak_MB: the whole"
echo "command on $THREADS threads."
