#!/usr/bin/env bash
# bench/curved.sh -- what a user waits for on curved and multi-region models, against the
# box (planar pipeline) at the same cell count in the same run: the whole command's wall time
# and peak memory (/usr/bin/time), per cell; the Delaunay phase the tool reports (CGAL's
# Delaunay_triangulation_3 of the same sites, in the same process) and the ratio of the
# wall time to it; and whether 2 threads write the same files as 1.
#   usage: [CELLS="100000"] [THREADS="1 2"] [MODELS="..."] [PIN=yes|no] bench/curved.sh [BUILD_DIR] [SHARED_DIR]
# Each model is first meshed at its default size and at two to four finer sizes to find the
# size that gives CELLS cells within 10% (size_for below). Every figure is measured in this
# run; nothing is stored.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
CELLS=${CELLS:-100000}
THREADS=${THREADS:-"1 2"}
geo="$shared/geometry"
MODELS=${MODELS:-"$geo/mergedPipes/mergedPipes.stl $geo/octantCutSphere/octantCutSphere.stl $geo/mergedChecks/mergedChecks.stl $geo/external/fandisk.off $geo/external/bunny.off"}
tool="$build/bin/polydual_mesh"
cmake --build "$build" --target polydual_mesh -j2 >/dev/null
work=$(mktemp -d /tmp/pdm3-bench-curved.XXXXXX)
trap 'rm -rf "$work"' EXIT

diag() { python3 "$here/../scripts/bbox_diagonal.py" "$1"; }   # bounding-box diagonal of an STL or OFF file

# One-thread runs go to one core, the same for the box and the models (PIN=no: where the
# scheduler puts them). The cores of a shared machine need not be equally fast: on the
# one these figures come from, a one-thread run took 1.45 times as long on core 0 as on
# core 1, and the ratio to the box depended on which core each run landed on.
PIN=${PIN:-yes}
pin() {    # pin THREADS: the command prefix for a run on THREADS threads
  if [ "$1" = 1 ] && [ "$PIN" = yes ] && command -v taskset >/dev/null; then echo "taskset -c $(( $(nproc) - 1 ))"; fi
}

# run MODEL H THREADS NAME: prints "cells wall_s peak_kB delaunay_s"
run() {
  local out="$work/$4"
  rm -rf "$out"
  /usr/bin/time -f "%e %M" -o "$work/time" $(pin "$3") "$tool" "$1" -o "$out" --size "$2" --threads "$3" --binary > "$work/log" 2>&1 \
    || { echo "FAILED: $1 at $2: $(tail -1 "$work/log")" >&2; return 1; }
  local cells delaunay
  cells=$(grep -o 'cells=[0-9]*' "$work/log" | tail -1 | cut -d= -f2)
  delaunay=$(grep -o 'delaunay [0-9.e-]* s' "$work/log" | tail -1 | awk '{print $2}')
  echo "$cells $(cat "$work/time") $delaunay"
}

# the size that gives about CELLS cells (within 10%): from a run at the default size, one at
# the size that cells ~ size^-3 predicts, then up to two more at the sizes the exponent
# measured between the last two runs predicts (kept within 2 and 4: where the boundary's
# cells count, as on the bunny, cells grow more slowly, and more so at coarse sizes)
size_for() {
  local h n hp np
  hp=$(python3 -c "print($(diag "$1") / 20)")
  np=$(run "$1" "$hp" 2 calib | awk '{print $1}')
  h=$(python3 -c "print($hp * ($np / $CELLS) ** (1 / 3))")
  n=$(run "$1" "$h" 2 calib | awk '{print $1}')
  for step in 1 2; do
    python3 -c "import sys; sys.exit(0 if abs($n / $CELLS - 1) < 0.1 else 1)" && break
    read -r hp np h < <(python3 -c "
import math
k = math.log($n / $np) / math.log($hp / $h) if $n != $np and $h != $hp else 3.0
k = min(max(k, 2.0), 4.0)
print($h, $n, $h * ($n / $CELLS) ** (1 / k))")
    n=$(run "$1" "$h" 2 calib | awk '{print $1}')
  done
  echo "$h"
}

table="$work/table"
echo "model threads size cells wall_s us_per_cell peak_MB KB_per_cell delaunay_s wall_over_delaunay" > "$table"
box="$geo/box/box.stl"
hbox=$(size_for "$box")
declare -A box_us
for t in $THREADS; do
  read -r cells wall kb del < <(run "$box" "$hbox" "$t" "box_$t")
  box_us[$t]=$(python3 -c "print(1e6 * $wall / $cells)")
  echo "box $t $hbox $cells $wall ${box_us[$t]} $((kb / 1024)) $(python3 -c "print($kb / $cells)") $del $(python3 -c "print($wall / $del)")" >> "$table"
done
same="$work/same"
: > "$same"
for m in $MODELS; do
  [ -f "$m" ] || { echo "skipped: no $m" >&2; continue; }
  name=$(basename "${m%.*}")
  h=$(size_for "$m")
  for t in $THREADS; do
    read -r cells wall kb del < <(run "$m" "$h" "$t" "${name}_$t")
    echo "$name $t $h $cells $wall $(python3 -c "print(1e6 * $wall / $cells)") $((kb / 1024)) $(python3 -c "print($kb / $cells)") $del $(python3 -c "print($wall / $del)")" >> "$table"
  done
  first=$(echo $THREADS | awk '{print $1}')
  for t in $THREADS; do
    [ "$t" = "$first" ] && continue
    if diff -rq "$work/${name}_$first/constant" "$work/${name}_$t/constant" >/dev/null; then r=same; else r=DIFFERENT; fi
    echo "$name: $t threads vs $first: $r files" >> "$same"
  done
  rm -rf "$work/${name}"_*
done

python3 - "$table" "$CELLS" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1])][1:]
box = {r[1]: float(r[5]) for r in rows if r[0] == 'box'}
print("curved and multi-region models at about %s cells, end to end (wall clock and peak RSS of the whole command)" % sys.argv[2])
print("%-16s %3s %9s %8s %8s %8s %8s %8s %9s %8s %9s" % ("model", "thr", "size", "cells", "wall s", "us/cell", "peak MB",
      "KB/cell", "Delaunay", "wall/DT", "vs box"))
for r in rows:
    print("%-16s %3s %9.4g %8s %8.2f %8.1f %8s %8.2f %9.3f %8.1f %9.2f" % (r[0], r[1], float(r[2]), r[3], float(r[4]), float(r[5]),
          r[6], float(r[7]), float(r[8]), float(r[9]), float(r[5]) / box[r[1]]))
print("vs box: per-cell wall time over the box's (planar pipeline) at about the same cell count, same threads")
print("Delaunay: the tool's Delaunay phase (CGAL's triangulation of the same sites, same process)")
PY
cat "$same"
