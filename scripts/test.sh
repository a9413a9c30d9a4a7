#!/usr/bin/env bash
# Runs every check and test of the project on a fresh machine (Rust and Python 3 only):
# formatting, clippy, the Rust tests, the FMU build, and the Python tests (fmpy, libcosim,
# ecos, PythonFMU) in a project-local virtual environment.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
# each step prints how long the previous one took, and the end the total (CI budget: 30 min)
t0=$SECONDS t_step=
step() {
    [ -z "$t_step" ] || printf '(%d s)\n' $((SECONDS - t_step))
    t_step=$SECONDS
    printf '\n== %s ==\n' "$*"
}
trap 'rc=$?; printf "(%d s)\n\ntest.sh: %s after %d s\n" $((SECONDS - t_step)) \
    "$([ $rc = 0 ] && echo passed || echo "FAILED (exit $rc)")" $((SECONDS - t0))' EXIT

step "system packages"
bash scripts/system-deps.sh

step "cross toolchain (scripts/cross-toolchain.sh: win64 + aarch64 builds, wine, qemu)"
bash scripts/cross-toolchain.sh

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings

# From here on every cargo build runs the release profile without fat LTO and with 16
# codegen units: the same numbers (no fast-math, no target features;
# tests/closed_loop_reference.rs checks them bit for bit), a fraction of the link time of ~25
# test binaries, and one build of each tool (build-fmu, servo-sim) serves every step. The
# shipped libraries keep the real profile: build-fmu strips CARGO_PROFILE_* from its library
# builds. Every cargo call here names --workspace: the features of the crate's self
# dev-dependency unify differently without it, and a single --test run would rebuild the
# library.
export CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16

step "cargo test (release profile: closed-loop runs are long)"
cargo test --workspace --release

step "closed-loop margins (printed)"
cargo test --workspace --release --test closed_loop -- --nocapture --test-threads 1 2>&1 | grep -E '^(\||[a-z].*:$|  min|  max|  RMS|  constraints|physical @|test result)'

step "reliability: bad-input matrices (FMI 2.0 and 3.0, cases per function), concurrency, numerics"
log=target/reliability-tests.log
if ! cargo test --workspace --release --test reliability_matrix --test reliability_matrix3 \
    --test reliability_concurrency --test reliability_numerics -- --nocapture --test-threads 2 \
    >"$log" 2>&1; then
    tail -n 80 "$log"
    echo "reliability tests FAILED (full output: $log)"
    exit 1
fi
grep -E '^([A-Za-z].*: [0-9]+ cases$|  fmi[23]|HydraulicServo: [0-9]+ steps|.*bit-identical|statics in)' "$log"

step "build the FMUs (FMI 2.0: linux64 + win64 in target/fmu, aarch64 in target/fmu-aarch64; FMI 3.0: all three in target/fmu3; real release profile)"
cargo run --release -p build-fmu -- --platforms linux64,win64,aarch64 --out target/fmu

step "reliability: valgrind memcheck of the C ABI (scripts/memcheck.sh)"
# memcheck of the shipped linux64 library, as build-fmu just built and packed it
MEMCHECK_LIB=target/release/libservo_fmu.so MEMCHECK_ROUNDS=${MEMCHECK_ROUNDS:-3} \
    MEMCHECK_STEPS=${MEMCHECK_STEPS:-200} bash scripts/memcheck.sh

step "reliability: short fuzz runs (scripts/fuzz.sh; nightly + cargo-fuzz)"
FUZZ_SECONDS=${FUZZ_SECONDS:-10} bash scripts/fuzz.sh

step "python environment"
bash scripts/python-env.sh

# The Python tests and the cross-platform tests run side by side: each is mostly one process
# at a time (fmpy, a master, wine, qemu), so together they fill the two cores. The cross
# tests build their own archives (target/fmu-cross*) so that neither rewrites what the other
# reads; their output is printed when both are done.
step "python tests, and beside them the cross platforms: win64 under wine, aarch64 under qemu (scripts/cross-test.sh)"
cross_log=target/cross-test.log
CROSS_FMU_DIR=target/fmu-cross bash scripts/cross-test.sh >"$cross_log" 2>&1 &
cross_pid=$!
py_rc=0
.venv/bin/python -m pytest -q --durations=12 tests/python || py_rc=$?
cross_rc=0
wait "$cross_pid" || cross_rc=$?
printf -- '\n-- cross platforms (scripts/cross-test.sh; log %s)\n' "$cross_log"
cat "$cross_log"
[ "$py_rc" = 0 ] || { echo "python tests FAILED (exit $py_rc)"; exit 1; }
[ "$cross_rc" = 0 ] || { echo "cross-platform tests FAILED (exit $cross_rc)"; exit 1; }
