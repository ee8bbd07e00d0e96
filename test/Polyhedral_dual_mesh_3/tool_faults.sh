#!/usr/bin/env bash
# tool_faults.sh TOOL SHARED [TRIES]
#
# The tool's output under faults (registered with ctest as tool_faults):
#   * killed (SIGKILL) at random moments while it meshes and writes a binary case of the
#     box (about 37,000 cells, OpenFOAM and VTU) over an existing case of the same name, TRIES times
#     (default 50): afterwards the case is, file for file, the old one or the complete new
#     one, never a mixture;
#   * over a file-size limit (ulimit -f) it exits non-zero with a message naming the
#     file, and the old case is intact, with nothing left beside it.
# Prints "N passed, M failed" last; exits non-zero if any check failed.
set -euo pipefail

if [ $# -lt 2 ]; then
    echo "usage: $0 TOOL SHARED [TRIES]" >&2
    exit 2
fi
TOOL="$1"
SHARED="$2"
TRIES="${3:-50}"
box="$SHARED/geometry/box/box.stl"

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "PASS: $*"; }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/pdm3-tool-faults.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

# the old case (coarser) and the new one, made undisturbed
"$TOOL" "$box" -o "$tmp/old" --size 0.1 --binary --format openfoam,vtu --quiet >/dev/null
start=$(date +%s%N)
"$TOOL" "$box" -o "$tmp/new" --size 0.03 --binary --format openfoam,vtu --quiet >/dev/null
T=$(( ($(date +%s%N) - start) / 1000000 ))     # ms
echo "the new case takes $T ms undisturbed"

same() { diff -r "$1" "$2" >/dev/null 2>&1; }

olds=0 news=0 mixed=0
for i in $(seq 1 "$TRIES"); do
    rm -rf "$tmp/case"
    cp -r "$tmp/old" "$tmp/case"
    # kill moments over the whole run, most of them near its end, where it writes
    if [ $((i % 3)) = 0 ]; then delay=$((RANDOM % (T + 1))); else delay=$((T * 7 / 10 + RANDOM % (T * 4 / 10 + 1))); fi
    "$TOOL" "$box" -o "$tmp/case" --size 0.03 --binary --format openfoam,vtu --quiet >/dev/null 2>&1 &
    pid=$!
    sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
    kill -9 $pid 2>/dev/null || true
    wait $pid 2>/dev/null || true
    if same "$tmp/case" "$tmp/old"; then olds=$((olds + 1))
    elif same "$tmp/case" "$tmp/new"; then news=$((news + 1))
    else mixed=$((mixed + 1)); echo "  try $i (killed at $delay ms): a mixture: $(diff -rq "$tmp/case" "$tmp/new" | head -n 3 | tr '\n' ' ')"
    fi
done
if [ $mixed = 0 ]; then
    pass "killed $TRIES times while meshing or writing: $olds times the old case, $news times the new one, never a mixture"
else
    fail "killed $TRIES times: $mixed mixtures ($olds old, $news new)"
fi

# a file-size limit of 1 MB (the points file alone is larger): a clear error, the old case intact
rm -rf "$tmp/case" "$tmp"/case.*
cp -r "$tmp/old" "$tmp/case"
rc=0
(ulimit -f 1024; "$TOOL" "$box" -o "$tmp/case" --size 0.03 --binary --quiet) >"$tmp/full.log" 2>&1 || rc=$?
left="$(cd "$tmp" && ls -d case.* 2>/dev/null | tr '\n' ' ' || true)"
if [ $rc != 0 ] && grep -q "File too large\|cannot write" "$tmp/full.log" && same "$tmp/case" "$tmp/old" && [ -z "$left" ]; then
    pass "over a file-size limit: exit $rc, '$(head -n 1 "$tmp/full.log")', the old case intact, nothing left beside it"
else
    fail "over a file-size limit: exit $rc, old case intact: $(same "$tmp/case" "$tmp/old" && echo yes || echo no), left: ${left:-nothing}"
    sed -e 's/^/    | /' "$tmp/full.log" | tail -n 5
fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
