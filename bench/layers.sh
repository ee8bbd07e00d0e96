#!/usr/bin/env bash
# The prism layer step (--layers), on its own and as a share of the whole command: each case
# is run with layers and without, same model, size and threads, in the same run. Per case:
# cells (and the layers' own), the whole command's wall time and peak RSS (/usr/bin/time),
# the tool's "layers" phase (the layers' inner surface, the walls' remeshing on curved
# models, the prisms; not the core's meshing) and its share of the wall time, and the same
# command without layers.
# Cases: the box at about CELLS cells (planar core), and mergedPipes at PIPES_SIZE (curved:
# the walls remeshed, the core the dual of a TetGen mesh). The default first layer: the
# layers together a quarter of the cell size.
#
# usage: [CELLS=1000000] [THREADS=2] [LAYERS=5] [PIPES_SIZE=0.05] bench/layers.sh [BUILD_DIR] [SHARED_DIR] [OUT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
out="${3:-$here/../build/layers_bench}"
CELLS="${CELLS:-1000000}"
THREADS="${THREADS:-2}"
LAYERS="${LAYERS:-5}"
PIPES_SIZE="${PIPES_SIZE:-0.05}"
mkdir -p "$out"
cmake --build "$build" --target polydual_mesh -j2 >/dev/null
tool="$build/bin/polydual_mesh"

# run NAME MODEL ARGS...: "cells wall_s peak_MB layers_s layer_cells"
run() {
  local name="$1" model="$2"; shift 2
  local d="$out/$name"
  rm -rf "$d"
  /usr/bin/time -f "%e %M" -o "$d.time" "$tool" "$model" -o "$d" --threads "$THREADS" --binary "$@" > "$d.log" 2>&1 ||
    { echo "layers: failed: $name (see $d.log)" >&2; return 1; }
  local log; log=$(tr '\r' '\n' < "$d.log")
  local cells; cells=$(sed -n 's/.*: cells=\([0-9]*\).*/\1/p' <<< "$log" | tail -1)
  local layers_s; layers_s=$(sed -n 's/^time: .*, layers \([0-9.e-]*\) s.*/\1/p' <<< "$log")
  local layer_cells; layer_cells=$(sed -n 's/^prism layers: \([0-9]*\) cells (cellZone.*/\1/p' <<< "$log")
  read -r wall kb < "$d.time"
  echo "$cells $wall $((kb / 1024)) ${layers_s:-0} ${layer_cells:-0}"
  rm -rf "$d"
}

box_size=$(python3 -c "print('%.4g' % (0.01 * (1006037 / $CELLS) ** (1 / 3)))")
table="$out/layers.md"
{
  echo "Prism layers ($LAYERS, growth 1.2), $THREADS threads, --binary; whole command (wall, peak RSS) with and without layers, same run."
  echo
  echo "| case | cells | layer cells | wall | peak | layer step | share of wall | without layers: cells, wall, peak |"
  echo "|---|---|---|---|---|---|---|---|"
} > "$table"
case_row() {  # LABEL NAME MODEL ARGS... (the layer arguments come first, then the common ones after --)
  local label="$1" name="$2" model="$3"; shift 3
  local with=() common=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do with+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  common=("$@")
  read -r c w m l lc < <(run "${name}_layers" "$model" "${common[@]}" "${with[@]}") || return 0
  read -r c0 w0 m0 _ _ < <(run "${name}_plain" "$model" "${common[@]}") || return 0
  printf '| %s | %s | %s | %.2f s | %s MB | %.2f s | %.0f%% | %s, %.2f s, %s MB |\n' "$label" "$c" "$lc" "$w" "$m" "$l" \
    "$(python3 -c "print(100 * $l / $w)")" "$c0" "$w0" "$m0" >> "$table"
}
case_row "box, --size $box_size" box "$shared/geometry/box/box.stl" --layers "$LAYERS" -- --size "$box_size"
case_row "mergedPipes, --size $PIPES_SIZE" pipes "$shared/geometry/mergedPipes/mergedPipes.stl" \
  --layers "$LAYERS" -- --size "$PIPES_SIZE"
cat "$table"
