#!/usr/bin/env bash
# mesh_3_checks.sh EXAMPLE SHARED
#
# The dual of make_mesh_3's output through the class (registered with ctest as
# example_dual_of_mesh_3_checkMesh): EXAMPLE (dual_of_mesh_3) meshes SHARED's fandisk with
# Mesh_3 at 0.05 and 0.03 of its bounding-box diagonal, takes the dual (the power diagram
# of Mesh_3's weighted vertices, where it fits) and writes it for OpenFOAM; each case must
# be valid (the example's own check, exit 0) and SHARED/tools/foam-check.sh --quick must say
# "Mesh OK". The OpenFOAM part prints SKIP when checkMesh is not on PATH (FAIL with CI=true).
set -euo pipefail

if [ $# -ne 2 ]; then
    echo "usage: $0 EXAMPLE SHARED" >&2
    exit 2
fi
EXAMPLE="$1"
SHARED="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

failed=0
for size in 0.05 0.03; do
    if ! "$EXAMPLE" "$SHARED/geometry/external/fandisk.off" "$size" "$work/fandisk$size" > "$work/log$size" 2>&1; then
        cat "$work/log$size"
        echo "FAIL: fandisk at $size: the example failed"
        failed=$((failed + 1))
        continue
    fi
    grep -E "^(make_mesh_3|dual|power)" "$work/log$size"
    if ! command -v checkMesh > /dev/null; then
        if [ "${CI:-}" = true ]; then echo "FAIL: checkMesh is not on PATH"; failed=$((failed + 1)); else echo "SKIP: no checkMesh"; fi
        continue
    fi
    if line=$(bash "$SHARED/tools/foam-check.sh" --quick "$work/fandisk$size" | tail -n 1) && [[ "$line" == *"Mesh OK"* ]]; then
        echo "PASS: fandisk at $size: $line"
    else
        echo "FAIL: fandisk at $size: $line"
        failed=$((failed + 1))
    fi
done
exit $failed
