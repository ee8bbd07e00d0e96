#!/usr/bin/env bash
# Renders the manual's figures: a clipped view of the mesh of each shared model, and of
# two models with prism layers (the pipes' junction, the concave vertex of the octant).
# Usage: scripts/render_figures.sh [BUILD_DIR] [SHARED_DIR]   (writes doc/Polyhedral_dual_mesh_3/fig/*.png)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
shared="${2:-$here/../shared}"
tool="$build/bin/polydual_mesh"
out="$here/doc/Polyhedral_dual_mesh_3/fig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
# model size
models="box:0.076 cavityClipped:0.075 octantCutSphere:0.138 mergedChecks:0.25 mergedPipes:0.071 octantCutSphereBlockMerge:0.15"
for entry in $models; do
  name="${entry%%:*}"; size="${entry##*:}"
  if "$tool" "$shared/geometry/$name/$name.stl" -o "$work/$name" --size "$size" --quiet; then
    python3 "$here/scripts/render_mesh.py" "$work/$name" -o "$out/$name.png" --title "$name, H = $size" -q
    echo "rendered $out/$name.png"
  else
    echo "no figure for $name: the mesher failed (see above)"
  fi
done
# prism layers: name, the tool's layer arguments, the title
layered=("mergedPipes|--layers 5 --first-layer 0.004|mergedPipes, 5 prism layers (T = 0.004)"
         "octantCutSphere|--layers 5|octantCutSphere, 5 prism layers")
for entry in "${layered[@]}"; do
  IFS='|' read -r name args title <<< "$entry"
  # shellcheck disable=SC2086
  if "$tool" "$shared/geometry/$name/$name.stl" -o "$work/layers_$name" $args --quiet; then
    python3 "$here/scripts/render_mesh.py" "$work/layers_$name" -o "$out/layers_$name.png" --zones on --title "$title" -q
    echo "rendered $out/layers_$name.png"
  else
    echo "no layer figure for $name: the mesher failed (see above)"
  fi
done
