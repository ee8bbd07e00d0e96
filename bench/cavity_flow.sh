#!/usr/bin/env bash
# bench/cavity_flow.sh -- what the concave-edge methods do to a flow: cavityClipped (the unit
# cube less the bar [0.6,1] x [0,0.4] x [0,1]) as a lid-driven cavity (lid y = 1 moving at
# U = (1 0 0), nu = 0.01: Re = 100), solved by icoFoam to time T_END (default 15, steady)
# on this package's planar-pipeline meshes at the default size H and at H/2 with
# --concave none, cut and cone, on the duals of TetGen's tetrahedralization at the same
# sizes with the strips of --concave insert and without them (--pipeline tetrahedral
# --concave cut: what the strips change), and on a hexahedral blockMesh reference of the same cavity
# (REF_N cells per unit length, default 40). Compared: the velocity profile Ux(y) along the
# vertical centre line x = z = 0.5 (100 points, OpenFOAM's `sets` sampling, cellPoint
# interpolation),
# as the L2 difference from the reference's, and the order of convergence of each method
# between the two sizes (h = cells^(-1/3)). Every figure is measured in this run.
# Writes OUT/cavity_flow.md (the table), OUT/profiles.tsv and, with matplotlib,
# OUT/centre_line_profiles.png; prints the table.
#
# usage: [T_END=15] [REF_N=40] [CO=0.5] bench/cavity_flow.sh [BUILD_DIR] [SHARED_DIR] [OUT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
out="${3:-$here/../build/cavity_flow}"
T_END=${T_END:-15}
REF_N=${REF_N:-40}
CO=${CO:-0.5}
tool="$build/bin/polydual_mesh"
stl="$shared/geometry/cavityClipped/cavityClipped.stl"
. "$shared/tools/foam-env.sh"
foam_env
cmake --build "$build" --target polydual_mesh -j2 >/dev/null
mkdir -p "$out"
out="$(cd "$out" && pwd)"
work=$(mktemp -d /tmp/pdm3-bench-flow.XXXXXX)
trap 'rm -rf "$work"' EXIT

# the hexahedral reference: three blocks of the L-shaped section, extruded along z
reference_mesh() {
  local c="$1" n06 n04 n1
  n06=$(( REF_N * 6 / 10 )); n04=$(( REF_N * 4 / 10 )); n1=$REF_N
  mkdir -p "$c/system" "$c/constant"
  foam_ensure_system "$c"
  cat > "$c/system/blockMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
convertToMeters 1;
vertices
(
  (0 0 0) (0.6 0 0) (0.6 0.4 0) (0 0.4 0) (0 1 0) (0.6 1 0) (1 0.4 0) (1 1 0)
  (0 0 1) (0.6 0 1) (0.6 0.4 1) (0 0.4 1) (0 1 1) (0.6 1 1) (1 0.4 1) (1 1 1)
);
blocks
(
  hex (0 1 2 3 8 9 10 11) ($n06 $n04 $n1) simpleGrading (1 1 1)
  hex (3 2 5 4 11 10 13 12) ($n06 $n06 $n1) simpleGrading (1 1 1)
  hex (2 6 7 5 10 14 15 13) ($n04 $n06 $n1) simpleGrading (1 1 1)
);
boundary
(
  lid { type wall; faces ((4 12 13 5) (5 13 15 7)); }
);
defaultPatch { name walls; type wall; }
EOF
  blockMesh -case "$c" > "$c.blockMesh.log" 2>&1
}

# solve CASE WORK: icoFoam to T_END on CASE's mesh (shared foam-ico.sh: lid, nu 0.01,
# deltaT = CO h / U with h = (volume of the bounding box / cells)^(1/3)), then the
# centre-line profile into WORK.xy; prints "status CoMax seconds"
solve() {
  local c="$1" w="$2" cells steps t0 line
  cells=$(sed -n 's/.*\bcells=\([0-9]*\).*/\1/p' <<< "$("$shared/tools/foam-check.sh" --quick "$c" 2>/dev/null | tail -1)")
  steps=$(python3 -c "import math; print(max(20, math.ceil($T_END / ($CO * (1.0 / $cells) ** (1 / 3.)))))")
  t0=$SECONDS
  line=$(NSTEPS=$steps CO=$CO NU=0.01 LID=lid "$shared/tools/foam-ico.sh" "$c" "$w" 2>&1 | tail -1 || true)
  cat > "$w/system/sampleLine" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object sampleLine; }
functions
{
  centreLine
  {
    type sets; libs ("libsampling.so"); interpolationScheme cellPoint; setFormat raw; fields (U);
    sets ( line { type uniform; axis y; start (0.5 0.005 0.5); end (0.5 0.995 0.5); nPoints 100; } );
  }
}
EOF
  postProcess -case "$w" -dict system/sampleLine -fields '(U)' -latestTime > "$w.sample.log" 2>&1 || true
  local xy
  xy=$(find "$w/postProcessing/centreLine" -name 'line_U.xy' 2>/dev/null | sort | tail -1)
  if [ -n "$xy" ]; then cp "$xy" "$w.xy"; else : > "$w.xy"; fi
  echo "$(cut -d' ' -f1 <<< "$line") $(sed -n 's/.*CoMax(run)=\([^ ]*\).*/\1/p' <<< "$line") $((SECONDS - t0)) $cells"
}

rows="$work/rows.tsv"
: > "$rows"
reference_mesh "$work/reference"
read -r status co secs cells < <(solve "$work/reference" "$work/reference-flow")
printf 'reference\tblockMesh hexahedra\t%s\t%s\t%s\t%s\t%s\n' "$cells" "$status" "$co" "$secs" "$work/reference-flow.xy" >> "$rows"
h=$(python3 "$here/../scripts/bbox_diagonal.py" "$stl" | awk '{ printf "%.6g", $1 / 20 }')
for s in "$h" "$(python3 -c "print($h / 2)")"; do
  for method in none cut cone insert tetrahedral-cut; do
    c="$work/cavity-$s-$method"
    case "$method" in
      tetrahedral-cut) args=(--pipeline tetrahedral --concave cut) ;;
      *) args=(--concave "$method") ;;
    esac
    "$tool" "$stl" -o "$c" --size "$s" "${args[@]}" > "$c.log" 2>&1
    read -r status co secs cells < <(solve "$c" "$c-flow")
    printf 'H=%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$s" "$method" "$cells" "$status" "$co" "$secs" "$c-flow.xy" >> "$rows"
  done
done

python3 - "$rows" "$out" <<'EOF'
import math, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
out = sys.argv[2]
def profile(path):
    try: return [tuple(float(x) for x in l.split()[:2]) for l in open(path) if l.strip()]
    except OSError: return []
ref = profile(rows[0][6])
def l2(p):
    if len(p) != len(ref) or not p: return float("nan")
    return math.sqrt(sum((a[1] - b[1]) ** 2 for a, b in zip(p, ref)) / len(ref))
table = ["| mesh | method | cells | icoFoam | CoMax | solve s | L2(Ux - reference) | order |", "|---|---|---|---|---|---|---|---|"]
errors = {}
with open(out + "/profiles.tsv", "w") as f:
    for r in rows:
        p = profile(r[6])
        e = l2(p) if r[0] != "reference" else 0.0
        errors.setdefault(r[1], []).append((int(r[2]), e))
        for y, u in p: f.write("%s\t%s\t%s\t%g\t%g\n" % (r[0], r[1], r[2], y, u))
for r in rows:
    e = dict((c, x) for c, x in errors[r[1]])[int(r[2])]
    order = ""
    pts = sorted(errors[r[1]])
    if r[0] != "reference" and len(pts) == 2 and int(r[2]) == pts[1][0] and all(x > 0 for _, x in pts):
        (c1, e1), (c2, e2) = pts
        order = "%.2f" % (math.log(e1 / e2) / math.log((c2 / c1) ** (1 / 3.)))
    table.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (r[0], r[1], r[2], r[3], r[4], r[5], "-" if r[0] == "reference" else "%.4g" % e, order))
open(out + "/cavity_flow.md", "w").write("\n".join(table) + "\n")
print("\n".join(table))
EOF

/usr/bin/python3 - "$out" <<'EOF' || echo "cavity_flow: no plot (matplotlib missing)" >&2
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
series = {}
for l in open(out + "/profiles.tsv"):
    mesh, method, cells, y, u = l.rstrip("\n").split("\t")
    series.setdefault("%s %s (%s cells)" % (mesh, method, cells), []).append((float(y), float(u)))
plt.figure(figsize=(5, 6))
for label, p in series.items():
    plt.plot([u for _, u in p], [y for y, _ in p], "k-" if label.startswith("reference") else "-", label=label, lw=1)
plt.xlabel("Ux on x = z = 0.5"); plt.ylabel("y"); plt.legend(fontsize=6); plt.title("cavityClipped, Re 100")
plt.tight_layout(); plt.savefig(out + "/centre_line_profiles.png", dpi=100)
print("plot: %s/centre_line_profiles.png" % out)
EOF
