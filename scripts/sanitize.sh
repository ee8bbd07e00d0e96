#!/usr/bin/env bash
# sanitize.sh -- build the unit tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (-DPDM3_SANITIZE=ON, in build-sanitize/) and run them; any report fails the run.
# Run by .ci/run after scripts/test.sh. Needs the packages of scripts/install-deps.sh.
# Built with clang at -O1 -g1: g++ takes over 25 minutes for test_dual_mesh with both
# sanitizers at -O1 or -O2, clang about 7. The tests run at small sizes (PDM3_SMALL=1:
# test_dual_mesh leaves out its cases that take more than a few seconds in Release).
set -euo pipefail
cd "$(dirname "$0")/.."

cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS="-O1 -g1" \
      -DPDM3_SANITIZE=ON -DPDM3_SHARED_DIR="$(pwd)/../shared" >/dev/null
cmake --build build-sanitize -j2 --target unit_tests
# ASan stops at its first report; UBSan reports every one and goes on: both fail the run
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=0"
export PDM3_SMALL=1
geometry="$(pwd)/../shared/geometry"
status=0
for t in test_io_and_quality test_tetrahedral_dual test_dual_mesh test_prism_layers; do
    log="build-sanitize/$t.log"
    rc=0
    build-sanitize/bin/$t "$geometry" >"$log" 2>&1 || rc=$?
    reports=$(grep -c "runtime error:" "$log" || true)
    if [ $rc -ne 0 ] || [ "$reports" -gt 0 ]; then
        status=1
        echo "sanitize.sh: $t: exit $rc, $reports UBSan reports (log: $log)"
        grep -E "runtime error:|ERROR: (Address|Leak)Sanitizer|^FAIL" "$log" | sort | uniq -c | head -n 20
    else
        echo "sanitize.sh: $t: clean ($(tail -n 1 "$log"))"
    fi
done
exit $status
