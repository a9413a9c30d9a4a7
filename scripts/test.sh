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

# The tests run the release profile without fat LTO and with 16 codegen units: the same
# numbers (no fast-math, no target features; tests/closed_loop_reference.rs checks them
# bit for bit), a fraction of the link time of ~25 test binaries. The shipped libraries
# (build-fmu below) keep the real profile. Every cargo call here names --workspace: the
# features of the crate's self dev-dependency unify differently without it, and a single
# --test run would rebuild the library.
quick() { CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 "$@"; }

step "cargo test (release profile: closed-loop runs are long)"
quick cargo test --workspace --release

step "closed-loop margins (printed)"
quick cargo test --workspace --release --test closed_loop -- --nocapture --test-threads 1 2>&1 | grep -E '^(\||[a-z].*:$|  min|  max|  RMS|  constraints|physical @|test result)'

step "reliability: bad-input matrix (cases per function), concurrency, numerics"
log=target/reliability-tests.log
if ! quick cargo test --workspace --release --test reliability_matrix --test reliability_concurrency \
    --test reliability_numerics -- --nocapture --test-threads 2 >"$log" 2>&1; then
    tail -n 80 "$log"
    echo "reliability tests FAILED (full output: $log)"
    exit 1
fi
grep -E '^([A-Za-z].*: [0-9]+ cases$|  fmi2|HydraulicServo: [0-9]+ steps|.*bit-identical|statics in)' "$log"

step "reliability: valgrind memcheck of the C ABI (scripts/memcheck.sh)"
MEMCHECK_ROUNDS=${MEMCHECK_ROUNDS:-3} MEMCHECK_STEPS=${MEMCHECK_STEPS:-200} bash scripts/memcheck.sh

step "reliability: short fuzz runs (scripts/fuzz.sh; nightly + cargo-fuzz)"
FUZZ_SECONDS=${FUZZ_SECONDS:-10} bash scripts/fuzz.sh

step "build the FMUs (linux64 + win64 in target/fmu, aarch64 in target/fmu-aarch64; real release profile)"
cargo run --release -p build-fmu -- --platforms linux64,win64,aarch64 --out target/fmu

step "python environment"
bash scripts/python-env.sh

step "python tests"
.venv/bin/python -m pytest -q --durations=12 tests/python

step "cross platforms: win64 under wine, aarch64 under qemu (scripts/cross-test.sh)"
bash scripts/cross-test.sh
