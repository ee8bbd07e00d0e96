#!/usr/bin/env bash
# bench/concave.sh -- the paper's concave-edge methods side by side, every figure measured
# in this run (nothing stored):
#   1. the planar pipeline on the planar models with concave edges (cavityClipped; two
#      solids of cubes from bench/voxel_models.py: octantRemovedCube, a vertex of three
#      concave edges, and barOnWall, of two), at the default size and at half of it, with
#      --concave none, cut and cone;
#   2. the dual of the same tetrahedra (gmsh meshes of the shared models at two sizes, and
#      of mergedPipes with a sharp junction, by ../shared/tools/make-meshes.sh; the shared
#      .msh files without gmsh): this package's (--concave none and cut) and OpenFOAM's
#      polyDualMesh 60, plain and -concaveMultiCells (after gmshToFoam);
#   2b. the dual of TetGen's tetrahedralization of the single-region surfaces (--pipeline
#      tetrahedral, two sizes): --concave none, cut and insert (the strips of Algorithm II);
#   3. the curved construction (crust pipeline, whole Voronoi cells) on the shared models
#      that are curved or have several regions, at their default size.
# Per run: cells; concave cells by the tool's exact test (its summary; n/a for OpenFOAM's
# output) and by checkMesh -allGeometry; the smallest cell over the median of its
# neighbours and the max neighbour volume ratio (bench/cell_volumes.py, the same code for
# every mesher); for the cones, their volume over the median of the intact cells around
# them (the paper's claim: an order of magnitude smaller); max non-orthogonality and
# skewness and the verdict of checkMesh; the wall time of the meshing command.
# Writes OUT/concave.md (the table), OUT/ratios/*.tsv and, with matplotlib,
# OUT/volume_ratio_<model>.png (histograms of the neighbour volume ratio per method); then
# (unless FLOW=0) bench/cavity_flow.sh's lid-driven cavity into the same OUT.
#
# usage: [THREADS=2] [FLOW=1] bench/concave.sh [BUILD_DIR] [SHARED_DIR] [OUT]
# (as root it installs python3-matplotlib and gmsh if they are missing)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
out="${3:-$here/../build/concave}"
THREADS=${THREADS:-2}
tool="$build/bin/polydual_mesh"
geo="$shared/geometry"
. "$shared/tools/foam-env.sh"
foam_env
if [ "$(id -u)" -eq 0 ] && ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  apt-get install -y --no-install-recommends python3-matplotlib >/dev/null 2>&1 || true
fi
if [ "$(id -u)" -eq 0 ] && ! command -v gmsh >/dev/null 2>&1; then
  apt-get install -y --no-install-recommends gmsh >/dev/null 2>&1 || true
fi
cmake --build "$build" --target polydual_mesh -j2 >/dev/null
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out/ratios" "$out"/volume_ratio_*.png
mkdir -p "$out/ratios"
work=$(mktemp -d /tmp/pdm3-bench-concave.XXXXXX)
trap 'rm -rf "$work"' EXIT
python3 "$here/voxel_models.py" "$work/models"
table="$out/concave.md"

field() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p" <<< "$2" | head -1; }
# row MODEL MESH METHOD CASE WALL TOOL_LINE: measures CASE and appends a table row
row() {
  local model="$1" mesh="$2" method="$3" case="$4" wall="$5" line="$6" check vols tag
  if [ "$wall" = FAILED ]; then
    printf '| %s | %s | %s | FAILED | | | | | | | | | |\n' "$model" "$mesh" "$method" >> "$table"; return
  fi
  check=$("$shared/tools/foam-check.sh" "$case" 2>/dev/null | tail -1 || true)
  tag="$model--$(tr -c 'A-Za-z0-9.=\n' _ <<< "$mesh, $method")"
  vols=$(python3 "$here/cell_volumes.py" "$case" "$out/ratios/$tag.tsv")
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$model" "$mesh" "$method" \
    "$(field cells "$vols")" "$(field concaveCells "$line" || true)" "$(field concaveCells "$check")" \
    "$(field min_relative "$vols")" "$(field max_ratio "$vols")" "$(field cones_vs_intact_median "$vols")" \
    "$(field maxNonOrtho "$check" | cut -c1-5)" "$(field maxSkewness "$check" | cut -c1-5)" \
    "$(sed -n 's/.*=> //p' <<< "$check")" "$wall" >> "$table"
}
# ours CASE ARGS...: runs the tool, prints "wall" and leaves its last line in CASE.line
ours() {
  local case="$1"; shift
  if /usr/bin/time -f "%e" -o "$case.time" "$tool" "$@" -o "$case" --threads "$THREADS" > "$case.log" 2>&1
  then tail -1 "$case.log" > "$case.line"; cat "$case.time"; else echo > "$case.line"; echo FAILED; fi
}
# size MODEL: the tool's default size (bounding-box diagonal / 20)
size_of() { python3 "$here/../scripts/bbox_diagonal.py" "$1" | awk '{ printf "%.6g", $1 / 20 }'; }

{
  echo "| model | mesh | method | cells | concave (exact) | concave (checkMesh) | smallest / neighbours | max neighbour ratio | cones / intact neighbours (median) | max non-ortho | max skewness | checkMesh | wall s |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$table"

# 1. the planar pipeline, two sizes, three methods
for model in "$geo/cavityClipped/cavityClipped.stl" "$work/models/octantRemovedCube.off" "$work/models/barOnWall.off"; do
  name=$(basename "${model%.*}")
  h=$(size_of "$model")
  for s in "$h" "$(python3 -c "print($h / 2)")"; do
    for method in none cut cone; do
      c="$work/$name-$s-$method"
      wall=$(ours "$c" "$model" --size "$s" --concave "$method")
      row "$name" "planar H=$s" "$method" "$c" "$wall" "$(cat "$c.line")"
    done
  done
done

# 2. the dual of the same tetrahedra: gmsh meshes of the shared models at two sizes
# (make-meshes.sh -s 1 and -s 0.7, about 3 times the tetrahedra) and of mergedPipes with a
# sharp junction (-D rf=0); without gmsh, the shared .msh files
meshes=()
if command -v gmsh >/dev/null 2>&1; then
  for scale in 1 0.7; do
    "$shared/tools/make-meshes.sh" -n -s "$scale" -o "$work/gmsh-$scale" \
      cavityClipped octantCutSphere octantCutSphereBlockMerge mergedChecks mergedPipes > "$work/gmsh-$scale.log" 2>&1 || true
    "$shared/tools/make-meshes.sh" -n -s "$scale" -o "$work/gmsh-rf0-$scale" -D rf=0 mergedPipes > "$work/gmsh-rf0-$scale.log" 2>&1 || true
    for name in cavityClipped octantCutSphere octantCutSphereBlockMerge mergedChecks mergedPipes; do
      meshes+=("$name|gmsh -s $scale|$work/gmsh-$scale/$name/$name.msh")
    done
    meshes+=("mergedPipes_rf0|gmsh -s $scale -D rf=0|$work/gmsh-rf0-$scale/mergedPipes/mergedPipes.msh")
  done
else
  for name in cavityClipped octantCutSphere octantCutSphereBlockMerge mergedChecks mergedPipes; do
    meshes+=("$name|$name.msh (shared)|$geo/$name/$name.msh")
  done
fi
for entry in "${meshes[@]}"; do
  IFS='|' read -r name label msh <<< "$entry"
  [ -f "$msh" ] || continue
  key="$name-$(tr -c 'A-Za-z0-9\n' _ <<< "$label")"
  for method in none cut; do
    c="$work/$key-tets-$method"
    wall=$(ours "$c" "$msh" --concave "$method")
    row "$name" "$label" "tet dual, $method" "$c" "$wall" "$(cat "$c.line")"
  done
  d="$work/$key-foam"
  mkdir -p "$d"
  foam_ensure_system "$d"
  if /usr/bin/time -f "%e" -o "$d.convert.time" gmshToFoam "$msh" -case "$d" > "$d.convert.log" 2>&1; then
    for opt in "" "-concaveMultiCells"; do
      e="$work/$key-dual${opt}"
      rm -rf "$e"; cp -r "$d" "$e"
      if (cd "$work" && /usr/bin/time -f "%e" -o "$e.time" polyDualMesh 60 $opt -overwrite -case "$e" > "$e.log" 2>&1); then
        wall=$(python3 -c "print(round($(cat "$d.convert.time") + $(cat "$e.time"), 2))")
      else wall=FAILED; fi
      row "$name" "$label" "polyDualMesh 60${opt:+ $opt}" "$e" "$wall" ""
    done
  fi
done

# 2b. the package's own primal: TetGen's tetrahedralization of each single-region surface
# (--pipeline tetrahedral) at the default size and at 0.7 of it, dualized with --concave
# none and cut, and with the strips of Algorithm II inserted (--concave insert: the same
# TetGen settings, the tetrahedra differ by the strips). The models with several regions
# are left out: the tetrahedral pipeline (and so insert) meshes one region.
for stl in "$geo"/{cavityClipped,octantCutSphere,mergedPipes}/*.stl "$work/gmsh-rf0-1/mergedPipes/mergedPipes.stl" \
           "$work/models/octantRemovedCube.off" "$work/models/barOnWall.off"; do
  [ -f "$stl" ] || continue
  name=$(basename "${stl%.*}")
  case "$stl" in *gmsh-rf0*) name=mergedPipes_rf0 ;; esac
  h=$(size_of "$stl")
  for s in "$h" "$(python3 -c "print(round($h * 0.7, 6))")"; do
    for method in none cut insert; do
      c="$work/$name-tetgen-$s-$method"
      wall=$(ours "$c" "$stl" --pipeline tetrahedral --size "$s" --concave "$method")
      row "$name" "TetGen H=$s" "tet dual, $method" "$c" "$wall" "$(cat "$c.line")"
    done
  done
done

# 3. the curved construction, at the default size
for stl in "$geo"/{octantCutSphere,octantCutSphereBlockMerge,mergedChecks,mergedPipes}/*.stl "$work/gmsh-rf0-1/mergedPipes/mergedPipes.stl"; do
  [ -f "$stl" ] || continue
  name=$(basename "${stl%.stl}")
  case "$stl" in *gmsh-rf0*) name=mergedPipes_rf0 ;; esac
  c="$work/$name-crust"
  wall=$(ours "$c" "$stl")
  row "$name" "crust, default H" "whole Voronoi cells" "$c" "$wall" "$(cat "$c.line")"
done
cat "$table"

/usr/bin/python3 - "$table" "$out" <<'EOF' || echo "concave: no plots (is python3-matplotlib installed?)" >&2
import glob, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[2]
by_model = {}
for path in sorted(glob.glob(os.path.join(out, "ratios", "*.tsv"))):
    tag = os.path.basename(path)[:-4]
    model, label = tag.split("--", 1)
    by_model.setdefault(model, []).append((label, [float(x) for x in open(path) if x.strip()]))
for model, series in by_model.items():
    plt.figure(figsize=(7, 4))
    bins = [10 ** (k / 10.0) for k in range(71)]     # ten per decade, 1 to 1e7
    for label, ratios in series:
        plt.hist([min(r, 9.9e6) for r in ratios], bins=bins, histtype="step", weights=[1.0 / len(ratios)] * len(ratios),
                 label=label.replace("_", " "))
    plt.xscale("log"); plt.yscale("log"); plt.xlabel("neighbour volume ratio (larger / smaller) per internal face")
    plt.ylabel("fraction of the internal faces"); plt.title(model); plt.legend(fontsize=6); plt.tight_layout()
    plt.savefig(os.path.join(out, "volume_ratio_%s.png" % model), dpi=100)
    plt.close()
print("plots: %s/volume_ratio_*.png" % out)
EOF
[ "${FLOW:-1}" = 0 ] || bash "$here/cavity_flow.sh" "$build" "$shared" "$out"
