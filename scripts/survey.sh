#!/usr/bin/env bash
# survey.sh -- mesh every shared and external model at its default size H (bounding-box
# diagonal / 20) and at H/2, H/4 (or the factors given in FACTORS), through one pipeline,
# and validate each case with checkMesh. One line per run: model, H, cells, wall time, peak
# memory, the tool's summary and checkMesh's verdict. With HAUSDORFF=1, also the worst
# distance between the mesh boundary and the input surface, both ways, over H
# (scripts/check_vtu.py on the case's VTU files, python3-vtk9).
#   [HAUSDORFF=1] scripts/survey.sh [PIPELINE] [OUTDIR]      (PIPELINE: auto, crust, general; default crust)
set -uo pipefail
cd "$(dirname "$0")/.."
PIPE=${1:-crust}
OUT=${2:-/tmp/pdm3-survey}
FACTORS=${FACTORS:-"1 2 4"}
TOOL=${TOOL:-build/bin/polydual_mesh}
SHARED=${SHARED:-../shared}
HAUSDORFF=${HAUSDORFF:-0}
formats=openfoam; [ "$HAUSDORFF" = 1 ] && formats=openfoam,vtu
mkdir -p "$OUT"
models=()
for d in "$SHARED"/geometry/*/; do n=$(basename "$d"); [ -f "$d/$n.stl" ] && models+=("$d/$n.stl"); done
for f in "$SHARED"/geometry/external/*.off; do models+=("$f"); done
diag() { python3 scripts/bbox_diagonal.py "$1"; }   # bounding-box diagonal of an STL or OFF file
for m in "${models[@]}"; do
  name=$(basename "${m%.*}")
  H=$(diag "$m")
  for f in $FACTORS; do
    h=$(python3 -c "print($H / 20 / $f)")
    case_dir="$OUT/${name}_$f"
    start=$(date +%s.%N)
    /usr/bin/time -f "%e %M" -o "$OUT/time" "$TOOL" "$m" -o "$case_dir" --size "$h" --pipeline "$PIPE" --format "$formats" --quiet > "$OUT/log" 2>&1
    rc=$?
    read -r wall kb < <(tail -1 "$OUT/time") || true
    summary=$(tail -1 "$OUT/log" | sed 's/^polydual_mesh: [^:]*: //')
    if [ $rc -eq 0 ]; then verdict=$("$SHARED"/tools/foam-check.sh "$case_dir" 2>&1 | tail -1 | grep -o '=> .*'); else verdict="exit $rc"; fi
    if [ $rc -eq 0 ] && [ "$HAUSDORFF" = 1 ]; then
      verdict="$verdict | hausdorff/H=$(/usr/bin/python3 scripts/check_vtu.py "$case_dir" --surface "$m" --size "$h" 2>&1 | grep -o 'max/H [0-9.e+-]*' | cut -d' ' -f2)"
    fi
    printf '%-26s H/%-2s h=%-9.5g wall=%6.2fs peak=%5.0fMB %s | %s\n' "$name" "$f" "$h" "${wall:-0}" "$(( ${kb:-0} / 1024 ))" "$summary" "$verdict"
  done
done
