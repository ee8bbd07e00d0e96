#!/usr/bin/env bash
# tool_checks.sh TOOL SHARED
#
# End-to-end checks of the command-line tool polydual_mesh (registered with ctest as
# tool_cavityClipped_checkMesh):
#   * for the models cavityClipped and box: TOOL writes an OpenFOAM case at --size 0.1,
#     and SHARED/tools/foam-check.sh --quick says "Mesh OK" (exit 0);
#   * SHARED/tools/foam-ico.sh runs icoFoam on the cavityClipped case (exit 0);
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
