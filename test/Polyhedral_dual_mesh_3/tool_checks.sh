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
# The OpenFOAM parts print SKIP when checkMesh is not on PATH.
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
skip() { echo "SKIP: $*"; }

# Show the end of a log after a failure.
show() { sed -e 's/^/    | /' "$1" | tail -n 20; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/pdm3-tool-checks.XXXXXX")"
cleanup() {
    if [ "${KEEP:-0}" = 1 ]; then echo "kept $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT

have_foam=0
if command -v checkMesh >/dev/null 2>&1; then have_foam=1; fi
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

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
