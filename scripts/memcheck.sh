#!/usr/bin/env bash
# Memory checks of the FMU library as a C host sees it.
# 1. Freed pointers (no valgrind needed): tools/memcheck/freed_pointers.c runs under the
#    allocator of tools/memcheck/nofree.c (LD_PRELOAD; it never touches or reuses freed
#    memory) and checks that a freed instance and a freed FMU state have their cookies
#    cleared and are refused (fmi2DoStep / fmi3DoStep / fmi2SetFMUstate / fmi3SetFMUState:
#    Error). Run on the shipped library (MEMCHECK_LIB, as build-fmu built it with the real
#    release profile), this fails if the optimiser removed the clears.
# 2. valgrind memcheck: tools/memcheck/harness.c dlopens
# target/release/libservo_fmu.so and, for every model in modelDescription/, instantiates,
# runs, snapshots (get/set/overwrite/free), serializes/deserializes, provokes errors, resets,
# terminates and frees (see the harness). Then the FMI 3.0 functions: the Rust test binary
# of tests/fmi3_exports/ (both interfaces' lifecycles, bad input, FMU states and images,
# the early return at a barrier, the Jacobians; MEMCHECK_FMI3=0 skips it). Fails on any
# memcheck error and on any byte definitely or indirectly lost. MEMCHECK_VALGRIND=0 runs
# the freed-pointer check only.
#   MEMCHECK_ROUNDS=3 MEMCHECK_STEPS=200 bash scripts/memcheck.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
rounds=${MEMCHECK_ROUNDS:-5}
steps=${MEMCHECK_STEPS:-400}
lib=${MEMCHECK_LIB:-target/release/libservo_fmu.so}

[ -n "${MEMCHECK_LIB:-}" ] || cargo build --release --lib
mkdir -p target/memcheck

# 1. freed pointers under an allocator that keeps freed memory as the library left it
gcc -std=c11 -O2 -Wall -Wextra -Werror -shared -fPIC -o target/memcheck/nofree.so tools/memcheck/nofree.c
gcc -std=c11 -O1 -g -Wall -Wextra -Werror -o target/memcheck/freed_pointers tools/memcheck/freed_pointers.c -ldl
guid=$(grep -o 'guid="[^"]*"' modelDescription/HydraulicServo.xml | head -n 1 | cut -d'"' -f2)
if ! LD_PRELOAD="$root/target/memcheck/nofree.so" target/memcheck/freed_pointers "$lib" "$guid" \
    >target/memcheck/freed-pointers.log 2>&1; then
    cat target/memcheck/freed-pointers.log
    echo "memcheck: freed pointers FAILED ($lib; log: target/memcheck/freed-pointers.log)"
    exit 1
fi
tail -n 1 target/memcheck/freed-pointers.log
[ "${MEMCHECK_VALGRIND:-1}" = 1 ] || exit 0

# 2. valgrind memcheck
if ! command -v valgrind >/dev/null; then
    echo "memcheck: valgrind not installed: skipped"
    exit 0
fi
gcc -std=c11 -O1 -g -Wall -Wextra -Werror -o target/memcheck/harness tools/memcheck/harness.c -ldl -lm
log=target/memcheck/valgrind.log
set +e
valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
    --track-origins=yes --log-file="$log" \
    target/memcheck/harness "$lib" "$rounds" "$steps" modelDescription/*.xml
status=$?
set -e
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|in use at exit|total heap usage" "$log" | sed 's/^==[0-9]*== */  /'
if [ $status -ne 0 ]; then
    echo "memcheck FAILED (exit $status); full report: $log"
    exit 1
fi

[ "${MEMCHECK_FMI3:-1}" = 1 ] || exit 0
exe=$(cargo test --workspace --release --test fmi3_exports --no-run --message-format=json 2>/dev/null |
    python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "fmi3_exports":
        print(m["executable"])' | tail -n 1)
[ -x "$exe" ] || { echo "memcheck: no fmi3_exports test binary"; exit 1; }
log3=target/memcheck/valgrind-fmi3.log
set +e
valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
    --track-origins=yes --log-file="$log3" "$exe" --test-threads 1 -q >target/memcheck/fmi3-tests.log 2>&1
status=$?
set -e
echo "FMI 3.0 (tests/fmi3_exports/ under memcheck): $(grep -E '^test result' target/memcheck/fmi3-tests.log)"
grep -E "ERROR SUMMARY|definitely lost|indirectly lost" "$log3" | sed 's/^==[0-9]*== */  /'
if [ $status -ne 0 ]; then
    echo "memcheck of the FMI 3.0 tests FAILED (exit $status); full report: $log3"
    exit 1
fi
