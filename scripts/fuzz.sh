#!/usr/bin/env bash
# fuzz.sh [SECONDS] -- fuzz every reader with libFuzzer (clang -fsanitize=fuzzer,address,
# undefined): STL (ASCII and binary), OFF, OBJ, TetGen .smesh and .poly, .xyz points, and
# the tetrahedral meshes .mesh and .msh (read, then dualized),
# SECONDS each (default 30; env FUZZ_SECONDS too). Seeds: the small cubes in
# test/Polyhedral_dual_mesh_3/fuzz/seeds and the shared models. Inputs up to 1 MB; a crash,
# a hang (10 s) or an allocation over 2 GB fails the run, and the input that did it is kept
# in build-fuzz/crashes/FORMAT/ (commit it to test/Polyhedral_dual_mesh_3/fuzz/regressions/,
# which test_io_and_quality reads back). Run by .ci/run; needs clang and libclang-rt-14-dev.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-${FUZZ_SECONDS:-30}}"
shared="$(pwd)/../shared/geometry"
out=build-fuzz
mkdir -p "$out"

clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
        -I include test/Polyhedral_dual_mesh_3/fuzz/fuzz_readers.cpp -o "$out/fuzz_readers" -lgmp -lmpfr

failed=0
for format in ${FUZZ_FORMATS:-stl off obj smesh poly xyz mesh msh}; do
    seeds="$out/seeds/$format" corpus="$out/corpus/$format" crashes="$out/crashes/$format"
    rm -rf "$seeds" "$crashes"
    mkdir -p "$seeds" "$corpus" "$crashes"
    cp test/Polyhedral_dual_mesh_3/fuzz/seeds/*."$format" "$seeds/" 2>/dev/null || true
    cp "$shared"/*/*."$format" "$seeds/" 2>/dev/null || true
    rc=0
    PDM3_FUZZ_FORMAT=$format TMPDIR="${TMPDIR:-/tmp}" "$out/fuzz_readers" "$corpus" "$seeds" \
        -max_total_time="$seconds" -max_len=1048576 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
        -artifact_prefix="$crashes/" -print_final_stats=1 >"$out/$format.log" 2>&1 || rc=$?
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$format.log")"
    if [ $rc -ne 0 ] || [ -n "$(ls -A "$crashes")" ]; then
        failed=1
        echo "fuzz $format: FAILED (exit $rc) after ${runs:-?} inputs; kept in $crashes:"
        ls "$crashes"; grep -E 'ERROR|SUMMARY' "$out/$format.log" | head -n 5
    else
        echo "fuzz $format: ${runs:-?} inputs in $seconds s, no crash, hang or allocation over 2 GB"
    fi
done
exit $failed
