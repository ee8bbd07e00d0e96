#!/usr/bin/env bash
# What a user waits for: the whole polydual_mesh command, timed from outside (wall clock
# and peak RSS of the process, /usr/bin/time), beside the tool's own time line, against
#   - CGAL's Delaunay_triangulation_3 of the same sites, same run (bench_delaunay:
#     sequential, and the parallel triangulation on 2 threads for reference; run once as
#     it is and once with glibc's malloc on transparent huge pages, as the tool runs
#     itself, GLIBC_TUNABLES=glibc.malloc.hugetlb=1: the ratio is given against both), and
#   - OpenFOAM's own pipeline from the same box STL (tetgen -pq1.4a V, tetgenToFoam,
#     polyDualMesh 60), up to FOAM_MAX cells.
# Models: the box at about CELLS cells (planar pipeline), and the box with RANDOM_POINTS random
# points given by --points (--size 0.015). Every run writes a binary OpenFOAM case.
# Writes OUT/end_to_end.md (the table), OUT/end_to_end.tsv and, with matplotlib,
# OUT/time_per_cell.png and OUT/memory_per_cell.png; prints the table.
#
# usage: [CELLS="100000 1000000 5000000"] [THREADS="1 2"] [RANDOM_POINTS=300000] [FOAM_MAX=1000000]
#        bench/end_to_end.sh [BUILD_DIR] [SHARED_DIR] [OUT]
# (as root it installs tetgen and python3-matplotlib if they are missing)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
out="${3:-$here/../build/end_to_end}"
CELLS="${CELLS:-100000 1000000 5000000}"
THREADS="${THREADS:-1 2}"
RANDOM_POINTS="${RANDOM_POINTS:-300000}"
FOAM_MAX="${FOAM_MAX:-1000000}"
box="$shared/geometry/box/box.stl"
mkdir -p "$out"
out="$(cd "$out" && pwd)"

need=()
command -v tetgen >/dev/null 2>&1 || need+=(tetgen)
/usr/bin/python3 -c "import matplotlib" 2>/dev/null || need+=(python3-matplotlib)
if [ ${#need[@]} -gt 0 ] && [ "$(id -u)" -eq 0 ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${need[@]}" >/dev/null 2>&1 ||
    echo "end_to_end: could not install ${need[*]}" >&2
fi
cmake --build "$build" --target polydual_mesh bench_delaunay -j2 >/dev/null
tool="$build/bin/polydual_mesh"

# timed OUTPREFIX cmd... : runs cmd under /usr/bin/time; echoes "wall_s peak_MB"
timed() {
  local pre="$1"; shift
  /usr/bin/time -f "%e %M" -o "$pre.time" "$@" > "$pre.log" 2>&1 || { echo "end_to_end: failed: $* (see $pre.log)" >&2; return 1; }
  awk '{ printf "%s %.0f\n", $1, $2 / 1024 }' "$pre.time"
}
# the tool's own time line, as "name=seconds ..."
phases() { tr '\r' '\n' < "$1" | sed -n 's/^time: //p' | sed 's/ s,\? */ /g; s/\([a-z]\+\) \([0-9.e-]\+\)/\1=\2/g'; }
field() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p" <<< "$2"; }

tsv="$out/end_to_end.tsv"
echo -e "case\tthreads\tcells\twall_s\tpeak_MB\tdelaunay_seq_s\tdelaunay_par2_s\tdelaunay_peak_MB\tratio\tus_per_cell\tKB_per_cell\tphases\tdelaunay_seq_huge_s\tratio_huge" > "$tsv"

run_tool() {  # NAME THREADS ARGS...
  local name="$1" t="$2"; shift 2
  local d="$out/$name-t$t"
  rm -rf "$d" "$d.xyz"
  local tm; tm=$(timed "$d" "$tool" "$box" "$@" --threads "$t" --binary -o "$d" --write-sites "$d.xyz") || return 0
  local wall="${tm% *}" peak="${tm#* }"
  local cells; cells=$(sed -n 's/.*cells=\([0-9]*\).*/\1/p' "$d.log" | tail -1)
  local dl; dl=$(timed "$d.delaunay" "$build/bin/bench_delaunay" "$d.xyz" 2)
  local seq par
  seq=$(sed -n 's/.* sequential \([0-9.e-]*\).*/\1/p' "$d.delaunay.log")
  par=$(sed -n 's/.* parallel 2 \([0-9.e-]*\).*/\1/p' "$d.delaunay.log")
  timed "$d.delaunay-huge" env GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$build/bin/bench_delaunay" "$d.xyz" 1 > /dev/null
  local huge; huge=$(sed -n 's/.* sequential \([0-9.e-]*\).*/\1/p' "$d.delaunay-huge.log")
  local ph; ph=$(phases "$d.log" | tr ' ' ',')
  awk -v n="$name" -v t="$t" -v c="$cells" -v w="$wall" -v p="$peak" -v s="$seq" -v q="${par:-nan}" -v dm="${dl#* }" -v ph="$ph" -v hs="$huge" 'BEGIN {
    printf "%s\t%s\t%d\t%.2f\t%d\t%.2f\t%s\t%d\t%.2f\t%.1f\t%.2f\t%s\t%.2f\t%.2f\n", n, t, c, w, p, s, q, dm, w / s, 1e6 * w / c, 1024 * p / c, ph, hs, w / hs }' >> "$tsv"
  rm -rf "$d" "$d.xyz"
}

run_foam() {  # CELLS: tetgen -pq1.4a V on the STL, tetgenToFoam, polyDualMesh 60
  local n="$1" d="$out/foam-$1"
  . "$shared/tools/foam-env.sh"
  foam_env || return 0
  command -v tetgen >/dev/null 2>&1 || { echo "end_to_end: no tetgen, OpenFOAM pipeline skipped" >&2; return 0; }
  rm -rf "$d"; mkdir -p "$d/constant"
  foam_ensure_system "$d"
  sed -i 's/^writeFormat .*/writeFormat     binary;/' "$d/system/controlDict"     # as the tool writes
  cp "$box" "$d/box.stl"
  # a box of volume 1: one dual cell per tetrahedron vertex; tetgen -q makes about half
  # its tetrahedra smaller than the bound, about 5.7 per vertex
  local v; v=$(awk -v n="$n" 'BEGIN { printf "%.3g", 2 / (5.7 * n) }')
  local a b c
  a=$(timed "$d.tetgen" tetgen -pq1.4a"$v" "$d/box.stl") || return 0
  b=$(cd "$d" && timed "$d.tetgenToFoam" tetgenToFoam box.1) || return 0
  c=$(cd "$d" && timed "$d.polyDualMesh" polyDualMesh 60 -overwrite) || return 0
  local cells; cells=$(grep -a -m1 -o 'nCells: *[0-9]*' "$d/constant/polyMesh/owner" | grep -o '[0-9]*')
  awk -v n="foam" -v c="$cells" -v a="$a" -v b="$b" -v cc="$c" 'BEGIN {
    split(a, x, " "); split(b, y, " "); split(cc, z, " ");
    w = x[1] + y[1] + z[1]; p = x[2]; if (y[2] > p) p = y[2]; if (z[2] > p) p = z[2];
    printf "%s\t1\t%d\t%.2f\t%d\tnan\tnan\t0\tnan\t%.1f\t%.2f\ttetgen=%s,tetgenToFoam=%s,polyDualMesh=%s\tnan\tnan\n", n, c, w, p, 1e6 * w / c, 1024 * p / c, x[1], y[1], z[1] }' >> "$tsv"
  rm -rf "$d"
}

for n in $CELLS; do
  h=$(awk -v n="$n" 'BEGIN { printf "%.6g", exp(log(1 / n) / 3) }')     # the box has volume 1
  for t in $THREADS; do run_tool "box-$n" "$t" --size "$h"; done
  if [ "$n" -le "$FOAM_MAX" ]; then run_foam "$n"; fi
done
if [ "$RANDOM_POINTS" -gt 0 ]; then
  /usr/bin/python3 -c "
import random
random.seed(1)
with open('$out/random.xyz', 'w') as f:
    for i in range($RANDOM_POINTS): f.write('%.17g %.17g %.17g\n' % (random.random(), random.random(), random.random()))"
  for t in $THREADS; do run_tool "random-$RANDOM_POINTS" "$t" --size 0.015 --points "$out/random.xyz"; done
fi

table="$out/end_to_end.md"
{
  echo "Box (planar pipeline) and $RANDOM_POINTS random points in it; $(nproc) cores; whole command (wall, peak RSS) against CGAL's sequential Delaunay of the same sites in the same run (ratio = wall / Delaunay; huge: the Delaunay with glibc's malloc on transparent huge pages, as the tool runs). OpenFOAM: tetgen -pq1.4 + tetgenToFoam + polyDualMesh 60 (one thread, times summed, peak = the largest)."
  echo
  echo "| case | threads | cells | wall s | peak MB | CGAL Delaunay s (seq / seq huge / 2 threads) | ratio (/ huge) | us per cell | KB per cell | phases (s) |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  tail -n +2 "$tsv" | awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s / %s / %s | %s (%s) | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $13, $7, $9, $14, $10, $11, $12 }'
  echo
  /usr/bin/python3 - "$tsv" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
tool = [r for r in rows if r["case"].startswith("box")]
for f in (r for r in rows if r["case"] == "foam"):
    for t in sorted({r["threads"] for r in tool}):
        near = min((r for r in tool if r["threads"] == t), key=lambda r: abs(int(r["cells"]) - int(f["cells"])), default=None)
        if near is None: continue
        print("- OpenFOAM pipeline at %s cells against polydual_mesh on %s thread(s) at %s cells, per cell: %.1fx the time, %.1fx the memory" % (
            f["cells"], t, near["cells"], float(f["us_per_cell"]) / float(near["us_per_cell"]), float(f["KB_per_cell"]) / float(near["KB_per_cell"])))
EOF
} > "$table"
cat "$table"

/usr/bin/python3 - "$tsv" "$out" <<'EOF' || echo "end_to_end: no plots (matplotlib missing)" >&2
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
series = {}
for r in rows:
    if r["case"].startswith("random"): continue
    key = "OpenFOAM pipeline" if r["case"] == "foam" else "polydual_mesh, %s thread(s)" % r["threads"]
    series.setdefault(key, []).append((int(r["cells"]), float(r["us_per_cell"]), float(r["KB_per_cell"])))
    if r["case"] != "foam" and r["threads"] == "1":
        series.setdefault("CGAL Delaunay (sequential)", []).append(
            (int(r["cells"]), 1e6 * float(r["delaunay_seq_s"]) / int(r["cells"]), 1024 * float(r["delaunay_peak_MB"]) / int(r["cells"])))
for column, name, label in ((1, "time_per_cell.png", "wall time per cell (us)"), (2, "memory_per_cell.png", "peak memory per cell (KB)")):
    plt.figure(figsize=(6, 4))
    for key, points in sorted(series.items()):
        points.sort()
        plt.plot([p[0] for p in points], [p[column] for p in points], marker="o", label=key)
    plt.xscale("log"); plt.yscale("log"); plt.xlabel("cells"); plt.ylabel(label); plt.grid(True, which="both", alpha=0.3)
    plt.legend(fontsize=8); plt.title("box, end to end"); plt.tight_layout(); plt.savefig(sys.argv[2] + "/" + name, dpi=100)
print("plots: %s/time_per_cell.png %s/memory_per_cell.png" % (sys.argv[2], sys.argv[2]))
EOF
