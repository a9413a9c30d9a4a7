#!/usr/bin/env bash
# valgrind memcheck of the FMU library as a C host sees it: tools/memcheck/harness.c dlopens
# target/release/libservo_fmu.so and, for every model in modelDescription/, instantiates,
# runs, snapshots (get/set/overwrite/free), serializes/deserializes, provokes errors, resets,
# terminates and frees (see the harness). Fails on any memcheck error and on any byte
# definitely or indirectly lost.
#   MEMCHECK_ROUNDS=3 MEMCHECK_STEPS=200 bash scripts/memcheck.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
rounds=${MEMCHECK_ROUNDS:-5}
steps=${MEMCHECK_STEPS:-400}
lib=${MEMCHECK_LIB:-target/release/libservo_fmu.so}

if ! command -v valgrind >/dev/null; then
    echo "memcheck: valgrind not installed: skipped"
    exit 0
fi
[ -n "${MEMCHECK_LIB:-}" ] || cargo build --release --lib
mkdir -p target/memcheck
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
