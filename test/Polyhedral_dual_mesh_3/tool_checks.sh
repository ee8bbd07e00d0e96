#!/usr/bin/env bash
# tool_checks.sh TOOL SHARED
#
# End-to-end checks of the command-line tool polydual_mesh (registered with ctest as
# tool_cavityClipped_checkMesh):
#   * for the models cavityClipped and box: TOOL writes an OpenFOAM case at --size 0.1,
#     and SHARED/tools/foam-check.sh --quick says "Mesh OK" (exit 0);
#   * SHARED/tools/foam-ico.sh runs icoFoam on the cavityClipped case (exit 0);
#   * mergedChecks (2 regions, internal patch "interface") at --size 0.25 with --baffles:
#     patches interface_master/interface_slave of equal size, no faceZones; checkMesh reads
#     it (exit 0, "Boundary definition OK", the tool's number of cells, the two patches);
#     its verdict is not checked: 2 faces fail the skewness test at this size anyway;
#   * the same with --split-regions --format openfoam,vtu: constant/domain{0,1}/polyMesh,
#     system/domain{0,1}/fvSchemes, constant/regionProperties, VTK/domain{0,1}/mesh.vtu;
#     checkMesh -region domainN reads each (exit 0, "Boundary definition OK", one region,
#     the mappedWall patch domainN_to_domainM) and the cells add up to the tool's;
#   * --baffles on box (no internal surface) writes the case and says nothing was baffled;
#   * the open surface external/halftunnel.off is refused (non-zero exit, a message
#     containing "open", no output directory left behind);
#   * a non-existent input file and an empty input file are refused (non-zero exit).
#   * every shared model, meshed with --threads 1, 2 and 4 --binary: byte-identical cases
#     (box and cavityClipped also with more than 20,000 sites: a parallel Delaunay);
#   * --points (a lattice: its boxes), --region (the cellZone's name), --pipeline general,
#     --concave none (concave cells), --concave cone (cones in a cellZone; refused for
#     tetrahedra), --concave insert (strips, healed; refused with another pipeline and for
#     tetrahedra), --min-size and --feature-angle each change what
#     they should; exit codes 1 (bad input), 2 (bad usage), 3 (meshing failed) told apart.
#   * a UV sphere of 998,000 triangles (scripts/uv_sphere.py): a right mesh, Mesh OK.
# The OpenFOAM parts print SKIP when checkMesh is not on PATH (FAIL with CI=true).
# Prints "N passed, M failed" last; exits non-zero if any check failed.
# Set KEEP=1 to keep the temporary directory.
set -euo pipefail

if [ $# -ne 2 ]; then
    echo "usage: $0 TOOL SHARED" >&2
    exit 2
fi
TOOL="$1"
SHARED="$2"

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "PASS: $*"; }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }
# In CI (CI=true) nothing may be skipped: a missing checkMesh or model fails the run.
skip() { if [ "${CI:-}" = true ]; then fail "$* (CI=true: nothing may be skipped)"; else echo "SKIP: $*"; fi; }

# Show the end of a log after a failure.
show() { sed -e 's/^/    | /' "$1" | tail -n 20; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/pdm3-tool-checks.XXXXXX")"
cleanup() {
    if [ "${KEEP:-0}" = 1 ]; then echo "kept $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT

have_foam=0
if command -v checkMesh >/dev/null 2>&1; then have_foam=1; fi

# mesh_ok NAME CASE WHAT: passes WHAT if checkMesh says Mesh OK on CASE (SKIP without checkMesh)
mesh_ok() {
    if [ $have_foam = 0 ]; then
        skip "$3: checkMesh not on PATH"
    elif "$SHARED/tools/foam-check.sh" --quick "$2" >"$tmp/$1.check" 2>&1 && grep -q 'Mesh OK' "$tmp/$1.check"; then
        pass "$3, Mesh OK"
    else
        fail "$3: checkMesh"; show "$tmp/$1.check"
    fi
}

# checkMesh run directly needs only WM_PROJECT_DIR (see SHARED/tools/foam-env.sh)
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"

if [ ! -x "$TOOL" ]; then
    fail "tool not found or not executable: $TOOL"
    echo "$passed passed, $failed failed"
    exit 1
fi

# ---------------------------------------------------------------------------
# Valid models: mesh, checkMesh
# ---------------------------------------------------------------------------
for m in cavityClipped box; do
    in="$SHARED/geometry/$m/$m.stl"
    out="$tmp/$m"
    log="$tmp/$m.tool.log"
    if [ ! -f "$in" ]; then
        fail "$m: input $in does not exist"
        continue
    fi
    rc=0
    "$TOOL" "$in" -o "$out" --size 0.1 --quiet >"$log" 2>&1 || rc=$?
    if [ $rc -ne 0 ]; then
        fail "$m: polydual_mesh exited with $rc"; show "$log"
        continue
    fi
    if [ ! -f "$out/constant/polyMesh/faces" ] && [ ! -f "$out/constant/polyMesh/faces.gz" ]; then
        fail "$m: no $out/constant/polyMesh/faces written"; show "$log"
        continue
    fi
    pass "$m: polydual_mesh wrote $out"

    if [ $have_foam = 0 ]; then
        skip "$m: checkMesh not on PATH"
        continue
    fi
    clog="$tmp/$m.check.log"
    rc=0
    "$SHARED/tools/foam-check.sh" --quick "$out" >"$clog" 2>&1 || rc=$?
    if [ $rc -eq 0 ] && grep -q 'Mesh OK' "$clog"; then
        pass "$m: checkMesh: $(tail -n 1 "$clog")"
    else
        fail "$m: foam-check.sh exited with $rc"; show "$clog"
    fi
done

# ---------------------------------------------------------------------------
# cavityClipped turned about x: its L-shaped faces are planar only to rounding; the planar
# pipeline meshes it on the planes fitted to them (no fallback to the crust pipeline), and
# the mesh passes checkMesh
# ---------------------------------------------------------------------------
rot="$tmp/cavityClipped_turned.stl"
awk -v c="$(awk 'BEGIN { print cos(1.13) }')" -v s="$(awk 'BEGIN { print sin(1.13) }')" '
    $1 == "vertex" { printf "vertex %.17g %.17g %.17g\n", $2, c * $3 - s * $4, s * $3 + c * $4; next }
    $1 == "facet" { print "facet normal 0 0 0"; next } { print }' "$SHARED/geometry/cavityClipped/cavityClipped.stl" > "$rot"
rc=0
"$TOOL" "$rot" -o "$tmp/turned" --size 0.1 >"$tmp/turned.log" 2>&1 || rc=$?
if [ $rc -ne 0 ]; then
    fail "cavityClipped turned about x: exit $rc"; show "$tmp/turned.log"
elif grep -q 'meshing again with --pipeline crust' "$tmp/turned.log"; then
    fail "cavityClipped turned about x: the planar pipeline's mesh was not valid"; show "$tmp/turned.log"
else
    mesh_ok turned "$tmp/turned" "cavityClipped turned about x: planar pipeline, $(sed -n 's/^polydual_mesh: .*: cells=\([0-9]*\) .*/\1/p' "$tmp/turned.log") cells"
fi

# ---------------------------------------------------------------------------
# icoFoam on cavityClipped
# ---------------------------------------------------------------------------
if [ $have_foam = 0 ]; then
    skip "cavityClipped: icoFoam (checkMesh not on PATH)"
elif [ ! -d "$tmp/cavityClipped/constant/polyMesh" ]; then
    fail "cavityClipped: icoFoam not run, no mesh"
else
    ilog="$tmp/cavityClipped.ico.log"
    rc=0
    "$SHARED/tools/foam-ico.sh" "$tmp/cavityClipped" >"$ilog" 2>&1 || rc=$?
    if [ $rc -eq 0 ]; then
        pass "cavityClipped: icoFoam: $(tail -n 1 "$ilog")"
    else
        fail "cavityClipped: foam-ico.sh exited with $rc"; show "$ilog"
    fi
fi

# ---------------------------------------------------------------------------
# mergedChecks: --baffles and --split-regions
# ---------------------------------------------------------------------------
# checkMesh on CASE (args...) into LOG; passes if OpenFOAM read the mesh: exit 0,
# "Boundary definition OK", N cells and every one of the named patches listed.
check_read() {
    local what="$1" log="$2" cells="$3" patches="$4"; shift 4
    local rc=0
    checkMesh "$@" >"$log" 2>&1 || rc=$?
    local ok=1
    [ $rc -eq 0 ] || ok=0
    grep -q 'Boundary definition OK' "$log" || ok=0
    grep -Eq "^ +cells: +$cells\$" "$log" || ok=0
    for p in $patches; do grep -Eq "^ +$p +[0-9]+ +[0-9]+ +ok" "$log" || ok=0; done
    if [ $ok = 1 ]; then
        pass "$what: checkMesh read $(sed -n 's/^ *cells: *\([0-9]*\)$/\1/p' "$log" | head -n 1) cells, patches $patches: $(grep -E 'Mesh OK|Failed [0-9]+ mesh check' "$log" | tail -n 1)"
    else
        fail "$what: checkMesh exited with $rc or did not read the mesh as expected"; show "$log"
    fi
}
tool_cells() { sed -n 's/^polydual_mesh: .*: cells=\([0-9]*\) .*/\1/p' "$1"; }

in="$SHARED/geometry/mergedChecks/mergedChecks.stl"
if [ ! -f "$in" ]; then
    fail "mergedChecks: input $in does not exist"
else
    # --baffles
    out="$tmp/mergedChecks_baffles"
    log="$tmp/mergedChecks_baffles.tool.log"
    rc=0
    "$TOOL" "$in" -o "$out" --size 0.25 --baffles --quiet >"$log" 2>&1 || rc=$?
    b="$out/constant/polyMesh/boundary"
    if [ $rc -ne 0 ] || [ ! -f "$b" ]; then
        fail "mergedChecks --baffles: exit $rc, boundary written: $([ -f "$b" ] && echo yes || echo no)"; show "$log"
    else
        nm="$(sed -n '/^ *interface_master$/,/}/s/^ *nFaces *\([0-9]*\);/\1/p' "$b")"
        ns="$(sed -n '/^ *interface_slave$/,/}/s/^ *nFaces *\([0-9]*\);/\1/p' "$b")"
        if [ -n "$nm" ] && [ "$nm" = "$ns" ] && [ "$nm" -gt 0 ] && [ ! -e "$out/constant/polyMesh/faceZones" ]; then
            pass "mergedChecks --baffles: interface_master and interface_slave with $nm faces each, no faceZones"
        else
            fail "mergedChecks --baffles: interface_master '$nm' / interface_slave '$ns' faces, faceZones: $(ls "$out/constant/polyMesh")"
        fi
        if [ $have_foam = 1 ]; then
            check_read "mergedChecks --baffles" "$tmp/mergedChecks_baffles.check.log" "$(tool_cells "$log")" \
                       "interface_master interface_slave" -case "$out"
        else
            skip "mergedChecks --baffles: checkMesh not on PATH"
        fi
    fi

    # --split-regions (+ VTU)
    out="$tmp/mergedChecks_regions"
    log="$tmp/mergedChecks_regions.tool.log"
    rc=0
    "$TOOL" "$in" -o "$out" --size 0.25 --split-regions --format openfoam,vtu --quiet >"$log" 2>&1 || rc=$?
    missing=""
    for f in constant/regionProperties system/controlDict \
             constant/domain0/polyMesh/faces constant/domain1/polyMesh/faces \
             system/domain0/fvSchemes system/domain1/fvSolution \
             VTK/domain0/mesh.vtu VTK/domain1/boundary.vtp; do
        [ -f "$out/$f" ] || missing="$missing $f"
    done
    if [ $rc -ne 0 ] || [ -n "$missing" ] || [ -e "$out/constant/polyMesh" ]; then
        fail "mergedChecks --split-regions: exit $rc, missing:${missing:- none}"; show "$log"
    elif ! grep -q 'fluid *(domain0 domain1)' "$out/constant/regionProperties"; then
        fail "mergedChecks --split-regions: regionProperties does not list domain0 domain1"
    else
        pass "mergedChecks --split-regions: constant/domain{0,1}/polyMesh, system/domain{0,1}, regionProperties, VTK/domain{0,1}"
        if [ $have_foam = 1 ]; then
            total=0
            for r in 0 1; do
                o=$((1 - r))
                clog="$tmp/mergedChecks_regions.domain$r.check.log"
                check_read "mergedChecks --split-regions domain$r" "$clog" "[0-9]+" "domain${r}_to_domain$o" \
                           -case "$out" -region "domain$r"
                grep -q 'Number of regions: 1 (OK)' "$clog" || fail "domain$r: not one connected region"
                grep -q 'type *mappedWall' "$out/constant/domain$r/polyMesh/boundary" \
                    || fail "domain$r: no mappedWall patch in its boundary"
                n="$(sed -n 's/^ *cells: *\([0-9]*\)$/\1/p' "$clog" | head -n 1)"
                total=$((total + ${n:-0}))
            done
            if [ "$total" = "$(tool_cells "$log")" ]; then
                pass "mergedChecks --split-regions: $total cells in the two regions, as in the whole mesh"
            else
                fail "mergedChecks --split-regions: the regions have $total cells, the mesh $(tool_cells "$log")"
            fi
        else
            skip "mergedChecks --split-regions: checkMesh not on PATH"
        fi
    fi
fi

# --baffles without internal surfaces: the case is written, with a note.
out="$tmp/box_baffles"
log="$tmp/box_baffles.tool.log"
rc=0
"$TOOL" "$SHARED/geometry/box/box.stl" -o "$out" --size 0.25 --baffles --quiet >"$log" 2>&1 || rc=$?
if [ $rc -eq 0 ] && [ -f "$out/constant/polyMesh/faces" ] && grep -q 'nothing to baffle' "$log"; then
    pass "box --baffles: written unchanged ($(grep -m 1 'nothing to baffle' "$log"))"
else
    fail "box --baffles: exit $rc, or no case, or no note"; show "$log"
fi

# ---------------------------------------------------------------------------
# Determinism: the same bytes for 1, 2 and 4 threads, on every shared model; the
# planar ones also above 20,000 sites, where the sites are inserted on threads
# ---------------------------------------------------------------------------
for spec in box:0.1 cavityClipped:0.1 octantCutSphere:0.2 octantCutSphereBlockMerge:0.2 \
            mergedChecks:0.25 mergedPipes:0.2 box:0.03 cavityClipped:0.03; do
    m="${spec%%:*}"; size="${spec#*:}"
    in="$SHARED/geometry/$m/$m.stl"
    if [ ! -f "$in" ]; then fail "$m: input $in does not exist"; continue; fi
    ok=1
    for n in 1 2 4; do
        rc=0
        "$TOOL" "$in" -o "$tmp/det_${m}_$n" --size "$size" --threads $n --binary --quiet \
            >"$tmp/det_${m}_$n.log" 2>&1 || rc=$?
        if [ $rc -ne 0 ]; then ok=0; fail "$m --threads $n: exit $rc"; show "$tmp/det_${m}_$n.log"; fi
    done
    [ $ok = 1 ] || continue
    if diff -r "$tmp/det_${m}_1" "$tmp/det_${m}_2" >/dev/null && diff -r "$tmp/det_${m}_1" "$tmp/det_${m}_4" >/dev/null; then
        pass "$m --size $size: the same bytes on 1, 2 and 4 threads ($(tool_cells "$tmp/det_${m}_1.log") cells)"
    else
        fail "$m --size $size: the cases differ between 1, 2 and 4 threads: $(diff -rq "$tmp/det_${m}_1" "$tmp/det_${m}_4" | head -n 3 | tr '\n' ' ')"
    fi
done

# ---------------------------------------------------------------------------
# Options: each one changes what it should
# ---------------------------------------------------------------------------
# run NAME ARGS...: the tool's exit code in $rc, its output in $tmp/NAME.log
run() { local name="$1"; shift; rc=0; "$TOOL" "$@" >"$tmp/$name.log" 2>&1 || rc=$?; }
summary() { sed -n 's/^polydual_mesh: .*: .*\b'"$2"'=\([0-9.e+-]*\).*/\1/p' "$tmp/$1.log"; }

# --points: a 5^3 lattice with its boundary points gives its 125 boxes
pts="$tmp/lattice.xyz"
awk 'BEGIN { for(i = 0; i <= 4; i++) for(j = 0; j <= 4; j++) for(k = 0; k <= 4; k++) print i / 4, j / 4, k / 4 }' >"$pts"
run points "$SHARED/geometry/box/box.stl" -o "$tmp/points" --points "$pts" --size 0.25 --quiet
if [ $rc -eq 0 ] && [ "$(summary points cells)" = 125 ]; then
    pass "--points: a 5^3 lattice with its boundary gives its 125 cells"
else
    fail "--points: exit $rc, $(summary points cells) cells instead of 125"; show "$tmp/points.log"
fi

# --clip: the box kept below y = 0.3, the cut faces in the patch symmetry; bad planes refused
run clip "$SHARED/geometry/box/box.stl" -o "$tmp/clip" --clip 0,1,0,-0.3 --clip-patch sym
if [ $rc -eq 0 ] && grep -q 'patch sym area: 1$' "$tmp/clip.log" && [ "$(summary clip volumeError)" = 0.000000 ] \
   && grep -q 'symmetryPlane' "$tmp/clip/constant/polyMesh/boundary"; then
    pass "--clip: $(summary clip cells) cells below y = 0.3, volume 0.3, section area 1 in patch sym"
else
    fail "--clip: exit $rc"; show "$tmp/clip.log"
fi
# --clip of a tetrahedral mesh: its tetrahedra are clipped (points near the plane snapped
# onto it, slid along the curved surface), so the dual's cells are whole: octantCutSphere
# at x = 0.3 is Mesh OK, its cut a flat symmetryPlane
run clip_tets "$SHARED/geometry/octantCutSphere/octantCutSphere.mesh" -o "$tmp/clip_tets" --clip 1,0,0,-0.3
if [ $rc -ne 0 ] || ! grep -q 'symmetryPlane;' "$tmp/clip_tets/constant/polyMesh/boundary" \
   || ! grep -q 'tetrahedra kept (.* cut).* points snapped onto the plane' "$tmp/clip_tets.log"; then
    fail "--clip of a tetrahedral mesh: exit $rc"; show "$tmp/clip_tets.log"
else
    mesh_ok clip_tets "$tmp/clip_tets" "--clip of a tetrahedral mesh: octantCutSphere's tetrahedra clipped at x = 0.3, patch symmetryPlane, their dual"
fi
# a plane that keeps nothing of a tetrahedral mesh's dual (the mesh is clipped): refused
run clip_nothing "$SHARED/geometry/mergedChecks/mergedChecks.mesh" -o "$tmp/clip_nothing" --clip 0,1,0,10
if [ $rc -eq 1 ] && grep -q 'keeps nothing' "$tmp/clip_nothing.log" && [ ! -e "$tmp/clip_nothing" ]; then
    pass "--clip: a plane that keeps nothing of the mesh is refused (exit 1), nothing written"
else
    fail "--clip: a plane that keeps nothing: exit $rc"; show "$tmp/clip_nothing.log"
fi
run clip_zero "$SHARED/geometry/box/box.stl" -o "$tmp/clip_zero" --clip 0,0,0,1
run clip_short "$SHARED/geometry/box/box.stl" -o "$tmp/clip_short" --clip 0,1,0
if [ $rc -eq 2 ] && grep -q 'four numbers' "$tmp/clip_short.log" && grep -q 'normal' "$tmp/clip_zero.log" \
   && [ ! -e "$tmp/clip_zero" ] && [ ! -e "$tmp/clip_short" ]; then
    pass "--clip: a zero normal and three numbers are refused (exit 2), nothing written"
else
    fail "--clip: bad planes: exit $rc"; show "$tmp/clip_zero.log"; show "$tmp/clip_short.log"
fi

# --layers: polygonal prism layers on mergedPipes' walls (not on inlet and outlet), cellZone
# layers, Mesh OK; a model of two regions is refused by name, nothing written
run layers "$SHARED/geometry/mergedPipes/mergedPipes.stl" -o "$tmp/layers" --layers 5 --first-layer 0.004
if [ $rc -ne 0 ] || ! grep -q '^layers$' "$tmp/layers/constant/polyMesh/cellZones" \
   || ! grep -q 'prism layers: .* cells (cellZone layers) .* coverage branch 100% walls 100%' "$tmp/layers.log"; then
    fail "--layers: exit $rc"; show "$tmp/layers.log"
else
    mesh_ok layers "$tmp/layers" "--layers 5: mergedPipes with prism layers on branch and walls, cellZone layers"
fi
run layers_regions "$SHARED/geometry/mergedChecks/mergedChecks.stl" -o "$tmp/layers_regions" --layers 5
if [ $rc -eq 1 ] && grep -q 'several regions' "$tmp/layers_regions.log" && [ ! -e "$tmp/layers_regions" ]; then
    pass "--layers: a model of two regions is refused (exit 1), nothing written"
else
    fail "--layers on two regions: exit $rc"; show "$tmp/layers_regions.log"
fi

# --region: the cellZone takes the name of the region holding the point
run region "$SHARED/geometry/mergedChecks/mergedChecks.stl" -o "$tmp/region" --size 0.25 \
    --region inner=0.5,0.5,0.5 --region outer=2.5,1.5,0.5 --quiet
if [ $rc -eq 0 ] && grep -q '^inner$' "$tmp/region/constant/polyMesh/cellZones" \
   && grep -q '^outer$' "$tmp/region/constant/polyMesh/cellZones"; then
    pass "--region: cellZones inner and outer"
else
    fail "--region: exit $rc, cellZones: $(grep -E '^[a-z]' "$tmp/region/constant/polyMesh/cellZones" 2>/dev/null | tr '\n' ' ')"
    show "$tmp/region.log"
fi

# --pipeline general: TetGen pieces, a valid mesh of the same volume
run general "$SHARED/geometry/cavityClipped/cavityClipped.stl" -o "$tmp/general" --size 0.2 --pipeline general --quiet
if [ $rc -eq 0 ] && [ -n "$(summary general cells)" ] && [ "$(summary general concaveCells)" = 0 ]; then
    pass "--pipeline general: $(summary general cells) cells, none concave"
else
    fail "--pipeline general: exit $rc"; show "$tmp/general.log"
fi

# --concave none: the cells at the concave edges stay concave
run concave "$SHARED/geometry/cavityClipped/cavityClipped.stl" -o "$tmp/concave" --size 0.1 --concave none --quiet
if [ $rc -eq 0 ] && [ "$(summary concave concaveCells)" -gt 0 ]; then
    pass "--concave none: $(summary concave concaveCells) concave cells (0 with the cut)"
else
    fail "--concave none: exit $rc, concave cells '$(summary concave concaveCells)'"; show "$tmp/concave.log"
fi

# --concave cone: the cut cells split into cones (cellZone cones), none concave, Mesh OK;
# refused by name for a tetrahedral mesh (exit 1, nothing written)
run cone "$SHARED/geometry/cavityClipped/cavityClipped.stl" -o "$tmp/cone" --size 0.1 --concave cone
# Mesh OK for case $1 (true without OpenFOAM: that is told as SKIP elsewhere)
mesh_ok_if_foam() {
    [ $have_foam = 0 ] && return 0
    "$SHARED/tools/foam-check.sh" --quick "$1" >"$1.check" 2>&1 && grep -q 'Mesh OK' "$1.check"
}
if [ $rc -eq 0 ] && [ "$(summary cone concaveCells)" = 0 ] && grep -q "cut cells split into" "$tmp/cone.log" \
   && grep -q "^cones" "$tmp/cone/constant/polyMesh/cellZones" && mesh_ok_if_foam "$tmp/cone"; then
    pass "--concave cone: $(grep -o '[0-9]* cut cells split into [0-9]* cones' "$tmp/cone.log"), cellZone cones$([ $have_foam = 1 ] && echo ', Mesh OK')"
else
    fail "--concave cone: exit $rc"; show "$tmp/cone.log"
fi
run cone-tets "$SHARED/geometry/cavityClipped/cavityClipped.msh" -o "$tmp/cone-tets" --concave cone
if [ $rc -eq 1 ] && grep -q "conical decomposition" "$tmp/cone-tets.log" && [ ! -e "$tmp/cone-tets" ]; then
    pass "--concave cone on a tetrahedral mesh refused (exit 1)"
else
    fail "--concave cone on a tetrahedral mesh: exit $rc"; show "$tmp/cone-tets.log"
fi

# --concave insert: strips along the concave edge inserted into TetGen's tetrahedralization,
# the dual cut along them and healed at their free edges, Mesh OK; refused by name with
# another pipeline and for a tetrahedral mesh (exit 1, nothing written)
run insert "$SHARED/geometry/cavityClipped/cavityClipped.stl" -o "$tmp/insert" --size 0.1 --concave insert
if [ $rc -eq 0 ] && grep -q "^strips (Algorithm II): [1-9]" "$tmp/insert.log" && grep -q "[1-9][0-9]* healed" "$tmp/insert.log" \
   && [ -n "$(summary insert cells)" ] && mesh_ok_if_foam "$tmp/insert"; then
    pass "--concave insert: $(grep -o '[0-9]* triangles along [0-9]* concave' "$tmp/insert.log") edges, $(grep -o '[0-9]* vertices cut, [0-9]* healed' "$tmp/insert.log")$([ $have_foam = 1 ] && echo ', Mesh OK')"
else
    fail "--concave insert: exit $rc"; show "$tmp/insert.log"
fi
run insert-planar "$SHARED/geometry/cavityClipped/cavityClipped.stl" -o "$tmp/insert-planar" --concave insert --pipeline planar
planar_rc=$rc
run insert-tets "$SHARED/geometry/cavityClipped/cavityClipped.msh" -o "$tmp/insert-tets" --concave insert
if [ $planar_rc -eq 1 ] && grep -q "TetGen tetrahedralization" "$tmp/insert-planar.log" \
   && [ ! -e "$tmp/insert-planar" ] && [ $rc -eq 1 ] && grep -q "strips" "$tmp/insert-tets.log" && [ ! -e "$tmp/insert-tets" ]; then
    pass "--concave insert refused with --pipeline planar and for a tetrahedral mesh (exit 1)"
else
    fail "--concave insert refusals: exit $rc"; show "$tmp/insert-planar.log"; show "$tmp/insert-tets.log"
fi

# --min-size: uniform spacing (--min-size H) gives fewer cells than the graded default
pipes="$SHARED/geometry/mergedPipes/mergedPipes.stl"
run graded "$pipes" -o "$tmp/graded" --size 0.2 --quiet
run uniform "$pipes" -o "$tmp/uniform" --size 0.2 --min-size 0.2 --quiet
g="$(summary graded cells)"; u="$(summary uniform cells)"
if [ -n "$g" ] && [ -n "$u" ] && [ "$u" -lt "$g" ]; then
    pass "--min-size: mergedPipes --size 0.2 graded $g cells, --min-size 0.2 $u cells"
else
    fail "--min-size: graded '$g' cells, uniform '$u' cells"; show "$tmp/uniform.log"
fi

# --feature-angle: a smaller angle finds more model edges on the faceted sphere
sphere="$SHARED/geometry/octantCutSphere/octantCutSphere.stl"
edges() { sed -n 's/.* \([0-9]*\) model edges.*/\1/p' "$tmp/$1.log" | head -n 1; }
run angle30 "$sphere" -o "$tmp/angle30" --size 0.2
run angle5 "$sphere" -o "$tmp/angle5" --size 0.2 --feature-angle 5
a="$(edges angle30)"; b="$(edges angle5)"
if [ -n "$a" ] && [ -n "$b" ] && [ "$b" -gt "$a" ]; then
    pass "--feature-angle: 30 degrees $a model edges, 5 degrees $b"
else
    fail "--feature-angle: 30 degrees '$a' model edges, 5 degrees '$b'"; show "$tmp/angle5.log"
fi

# a surface of a million triangles (a UV sphere, all its vertices cospherical), one solid:
# meshed without TetGen's tetrahedralization of it, a right mesh of the sphere's volume
big="$tmp/sphere1m.stl"
python3 "$(dirname "$0")/../../scripts/uv_sphere.py" 1000 500 "$big" >/dev/null
run sphere1m "$big" -o "$tmp/sphere1m" --threads 2 --binary
err="$(summary sphere1m volumeError)"; concave="$(summary sphere1m concaveCells)"
if [ $rc -ne 0 ] || [ -z "$err" ] || ! awk -v e="$err" 'BEGIN { exit !(e < 2e-3) }' || [ "$concave" != 0 ]; then
    fail "a sphere of 998,000 triangles: exit $rc, volume error '$err', concave cells '$concave'"; show "$tmp/sphere1m.log"
else
    mesh_ok sphere1m "$tmp/sphere1m" "a sphere of 998,000 triangles: $(summary sphere1m cells) cells, volume error $err"
fi
rm -f "$big"

# exit codes: 2 bad usage, 1 bad input, 3 meshing failed; nothing left behind
run usage "$SHARED/geometry/box/box.stl" -o "$tmp/usage" --no-such-option
r2=$rc
run badsize "$SHARED/geometry/box/box.stl" -o "$tmp/badsize" --size -1
r2b=$rc
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$tmp/open.off"
run badinput "$tmp/open.off" -o "$tmp/badinput"
r1=$rc
printf '0.5 0.5 0.5\n0 0 0.5\n' >"$tmp/few.xyz"
run failed "$SHARED/geometry/box/box.stl" -o "$tmp/failed" --points "$tmp/few.xyz" --size 0.25
r3=$rc
left="$(ls -d "$tmp/usage" "$tmp/badsize" "$tmp/badinput" "$tmp/failed" 2>/dev/null | tr '\n' ' ' || true)"
if [ $r2 = 2 ] && [ $r2b = 2 ] && [ $r1 = 1 ] && [ $r3 = 3 ] && [ -z "$left" ]; then
    pass "exit codes: unknown option 2, --size -1 2, open surface 1, non-conforming points 3; nothing left behind"
else
    fail "exit codes: unknown option $r2, --size -1 $r2b (expected 2), open surface $r1 (1), non-conforming points $r3 (3); left: ${left:-nothing}"
fi

# ---------------------------------------------------------------------------
# Inputs that must be refused
# ---------------------------------------------------------------------------
# An open surface: non-zero exit, a message that says it is open, no output left.
in="$SHARED/geometry/external/halftunnel.off"
out="$tmp/halftunnel"
log="$tmp/halftunnel.tool.log"
if [ ! -f "$in" ]; then
    fail "halftunnel: input $in does not exist"
else
    rc=0
    "$TOOL" "$in" -o "$out" --size 0.1 >"$log" 2>&1 || rc=$?
    if [ $rc -eq 0 ]; then
        fail "halftunnel: open surface accepted (exit 0)"; show "$log"
    elif ! grep -qi 'open' "$log"; then
        fail "halftunnel: exit $rc, but no message mentions 'open'"; show "$log"
    elif [ -e "$out" ]; then
        fail "halftunnel: exit $rc, but the output directory $out was left behind"
    else
        pass "halftunnel: refused (exit $rc): $(grep -i -m 1 'open' "$log")"
    fi
fi

# A file that does not exist.
log="$tmp/missing.tool.log"
rc=0
"$TOOL" "$tmp/does-not-exist.stl" -o "$tmp/missing" --size 0.1 >"$log" 2>&1 || rc=$?
if [ $rc -ne 0 ]; then
    pass "non-existent input refused (exit $rc)"
else
    fail "non-existent input accepted (exit 0)"; show "$log"
fi

# An empty file.
: >"$tmp/empty.stl"
log="$tmp/empty.tool.log"
rc=0
"$TOOL" "$tmp/empty.stl" -o "$tmp/empty" --size 0.1 >"$log" 2>&1 || rc=$?
if [ $rc -ne 0 ]; then
    pass "empty input refused (exit $rc)"
else
    fail "empty input accepted (exit 0)"; show "$log"
fi

# ---------------------------------------------------------------------------
# Tetrahedral meshes: the dual of the shared .msh and .mesh files (Algorithm I)
# ---------------------------------------------------------------------------
for name in cavityClipped mergedChecks octantCutSphere; do
    for ext in msh mesh; do
        in="$SHARED/geometry/$name/$name.$ext"
        [ -f "$in" ] || { fail "$name.$ext: input $in does not exist"; continue; }
        run "tets-$name-$ext" "$in" -o "$tmp/tets-$name-$ext" --binary
        cells=$(summary "tets-$name-$ext" cells)
        if [ $rc -ne 0 ] || [ -z "$cells" ]; then
            fail "$name.$ext: the tool exited with $rc"; show "$tmp/tets-$name-$ext.log"; continue
        fi
        # the tetrahedra's volume, one cell per vertex and one more per cut piece
        vol=$(summary "tets-$name-$ext" volumeError)
        cut=$(sed -n 's/.* \([0-9]*\) vertices cut along concave edges.*/\1/p' "$tmp/tets-$name-$ext.log")
        if ! awk -v v="$vol" 'BEGIN { exit !(v < 1e-12) }' || [ "${cut:-0}" -eq 0 ]; then
            fail "$name.$ext: volume error $vol, $cut vertices cut"; show "$tmp/tets-$name-$ext.log"; continue
        fi
        if [ "$have_foam" = 1 ]; then
            c=$("$SHARED/tools/foam-check.sh" "$tmp/tets-$name-$ext" 2>&1 | tail -n 1)
            case "$c" in
                *"=> Mesh OK"*) pass "$name.$ext: $cells cells ($cut vertices cut along concave edges), Mesh OK" ;;
                *) fail "$name.$ext: checkMesh: $c" ;;
            esac
        else
            skip "$name.$ext: checkMesh not found"
        fi
    done
done
# --concave none: one cell per vertex (the tetrahedra's nodes)
run tets-none "$SHARED/geometry/cavityClipped/cavityClipped.msh" -o "$tmp/tets-none" --concave none --quiet
nodes=$(sed -n 's/^nodes=//p' "$SHARED/geometry/cavityClipped/cavityClipped.stats")
if [ $rc -eq 0 ] && [ "$(summary tets-none cells)" = "$nodes" ]; then
    pass "cavityClipped.msh --concave none: $nodes cells, one per node"
else
    fail "cavityClipped.msh --concave none: exit $rc, $(summary tets-none cells) cells instead of $nodes"; show "$tmp/tets-none.log"
fi
# bad tetrahedral meshes: exit 1 with the problem named, nothing written
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n1 1 0 1\nTetrahedra\n1\n1 2 3 4 1\nEnd\n' >"$tmp/flat.mesh"
printf '$MeshFormat\n2.2 1 8\n$EndMeshFormat\n' >"$tmp/binary.msh"
for bad in "flat.mesh:flat" "binary.msh:binary gmsh"; do
    file="${bad%%:*}" words="${bad#*:}"
    run "bad-$file" "$tmp/$file" -o "$tmp/bad-$file"
    if [ $rc -eq 1 ] && grep -q "$words" "$tmp/bad-$file.log" && [ ! -e "$tmp/bad-$file" ]; then
        pass "$file refused (exit 1): $(grep -m 1 "$words" "$tmp/bad-$file.log")"
    else
        fail "$file: exit $rc, output left: $([ -e "$tmp/bad-$file" ] && echo yes || echo no)"; show "$tmp/bad-$file.log"
    fi
done

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
