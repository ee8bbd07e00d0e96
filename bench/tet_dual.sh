#!/usr/bin/env bash
# bench/tet_dual.sh -- the dual of the same tetrahedra, two ways, side by side: this
# package's polydual_mesh on a gmsh .msh (or TetGen .ele), and OpenFOAM's own pipeline
# (gmshToFoam or tetgenToFoam, then polyDualMesh 60). For each: the whole command's wall
# time and peak memory (/usr/bin/time; OpenFOAM's two steps summed, the peak the larger),
# cells, checkMesh's verdict and failed checks, max non-orthogonality and skewness.
#   usage: [MESHES="a.msh b.ele ..."] [THREADS=2] bench/tet_dual.sh [BUILD_DIR] [SHARED_DIR]
# Default MESHES: every shared model's .msh. Every figure is measured in this run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
shared="${2:-$here/../../shared}"
THREADS=${THREADS:-2}
tool="$build/bin/polydual_mesh"
if [ -z "${MESHES:-}" ]; then MESHES=$(ls "$shared"/geometry/*/*.msh); fi
. "$shared/tools/foam-env.sh"
foam_env
cmake --build "$build" --target polydual_mesh -j2 >/dev/null
work=$(mktemp -d /tmp/pdm3-bench-tets.XXXXXX)
trap 'rm -rf "$work"' EXIT

# timed OUT CMD...: runs CMD under /usr/bin/time, prints "wall_s peak_kB" (FAILED on error)
timed() {
  local out="$1"; shift
  if /usr/bin/time -f "%e %M" -o "$out.time" "$@" > "$out.log" 2>&1; then cat "$out.time"; else echo "FAILED FAILED"; fi
}

# verdict CASE: "checkMesh-verdict failed-checks max-non-orthogonality max-skewness"
verdict() {
  local c
  c=$("$shared/tools/foam-check.sh" "$1" 2>/dev/null | tail -1 || true)
  echo "$(sed -n 's/.*=> //p' <<< "$c" | sed 's/Mesh OK/OK/') $(sed -n 's/.*\bfailed=\([^ ]*\).*/\1/p' <<< "$c")" \
       "$(sed -n 's/.*maxNonOrtho=\([0-9.]*\).*/\1/p' <<< "$c" | cut -c1-5)" \
       "$(sed -n 's/.*maxSkewness=\([0-9.]*\).*/\1/p' <<< "$c" | cut -c1-5)"
}

cells_of() { sed -n 's/.*\bcells=\([0-9]*\).*/\1/p' <<< "$("$shared/tools/foam-check.sh" "$1" 2>/dev/null | tail -1)"; }

printf '| mesh | tets | tool | wall s | peak MB | cells | checkMesh | failed checks | max non-ortho | max skewness |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
ok_tool=0 ok_foam=0 n=0
for mesh in $MESHES; do
  name=$(basename "${mesh%.*}")
  n=$((n + 1))
  # this package
  read -r wall peak < <(timed "$work/$name.pdm3" "$tool" "$mesh" -o "$work/$name.pdm3" --binary --threads "$THREADS")
  tets=$(sed -n 's/^read .* points, \([0-9]*\) tetrahedra.*/\1/p' "$work/$name.pdm3.log")
  read -r v1 f1 o1 s1 < <(verdict "$work/$name.pdm3")
  [ "$v1" = "OK" ] && ok_tool=$((ok_tool + 1))
  printf '| %s | %s | polydual_mesh | %s | %s | %s | %s | %s | %s | %s |\n' "$name" "$tets" "$wall" \
    "$([ "$peak" = FAILED ] && echo FAILED || echo $((peak / 1024)))" "$(cells_of "$work/$name.pdm3")" "$v1" "$f1" "$o1" "$s1"
  # OpenFOAM: convert, then polyDualMesh 60
  d="$work/$name.foam"
  mkdir -p "$d"
  foam_ensure_system "$d"
  case "$mesh" in
    *.msh) converter=gmshToFoam; read -r w1 p1 < <(timed "$d.convert" gmshToFoam "$mesh" -case "$d") ;;
    *.ele) converter=tetgenToFoam; read -r w1 p1 < <(timed "$d.convert" tetgenToFoam "${mesh%.ele}" -case "$d") ;;
  esac
  # in the scratch folder: polyDualMesh writes its feature .obj files to the current one
  read -r w2 p2 < <(cd "$work" && timed "$d.dual" polyDualMesh 60 -overwrite -case "$d")
  if [ "$w1" = FAILED ] || [ "$w2" = FAILED ]; then wall=FAILED peak=FAILED
  else wall=$(python3 -c "print(round($w1 + $w2, 2))"); peak=$(( (p1 > p2 ? p1 : p2) / 1024 )); fi
  read -r v2 f2 o2 s2 < <(verdict "$d")
  [ "$v2" = "OK" ] && ok_foam=$((ok_foam + 1))
  printf '| %s | %s | %s + polyDualMesh 60 | %s (%s + %s) | %s | %s | %s | %s | %s | %s |\n' "$name" "$tets" "$converter" "$wall" \
    "$w1" "$w2" "$peak" "$(cells_of "$d")" "$v2" "$f2" "$o2" "$s2"
done
echo
echo "Mesh OK: polydual_mesh $ok_tool of $n, polyDualMesh $ok_foam of $n"
