#!/usr/bin/env bash
# Runs every check and test of the project on a fresh machine (Rust and Python 3 only):
# formatting, clippy, the Rust tests, the FMU build, and the Python tests (fmpy, libcosim,
# ecos, PythonFMU) in a project-local virtual environment.
# What needs system packages (scripts/system-deps.sh: libtbb12 for ecospy, valgrind; the
# cross toolchain of scripts/cross-toolchain.sh: win64 and aarch64 builds, wine, qemu) is
# installed when the script can (root, or password-less sudo) and otherwise skipped with a
# line `SKIPPED: <reason>`. Under CI (CI=true) all of it is installed and required: what is
# missing fails the run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
ci=false
[ "${CI:-}" = true ] && ci=true
can_install() { [ "$(id -u)" -eq 0 ] || { command -v sudo >/dev/null && sudo -n true 2>/dev/null; }; }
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
cross=true
if bash scripts/cross-toolchain.sh --check; then
    :
elif $ci; then
    bash scripts/cross-toolchain.sh
elif ! { can_install && bash scripts/cross-toolchain.sh; }; then
    cross=false
    echo "SKIPPED: cross toolchain not installed (installing it needs root and Debian packages):" \
        "no win64 and aarch64 builds, no tests under wine and qemu (sudo bash scripts/cross-toolchain.sh adds them)"
fi
platforms=linux64
$cross && platforms=linux64,win64,aarch64

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings

# From here on every cargo build runs the release profile without fat LTO and with 16
# codegen units: the same numbers (no fast-math, no target features;
# servo-model/tests/closed_loop_reference.rs checks them bit for bit), a fraction of the link time of ~25
# test binaries, and one build of each tool (build-fmu, servo-sim) serves every step. The
# shipped libraries keep the real profile: build-fmu strips CARGO_PROFILE_* from its library
# builds. Every cargo call here names --workspace: the features of the crate's self
# dev-dependency unify differently without it, and a single --test run would rebuild the
# library.
export CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16

# The closed-loop tests and the reliability binaries run once, in their own steps below (their
# printed figures are the point); this step runs every other test target of the workspace.
once=(closed_loop bad_input reliability_concurrency reliability_numerics)
mapfile -t others < <(cargo metadata --no-deps --format-version 1 | python3 -c '
import json, sys
once = set(sys.argv[1:])
names = {t["name"] for p in json.load(sys.stdin)["packages"] for t in p["targets"]
         if "test" in t["kind"]}
missing = once - names
if missing:
    sys.exit(f"test.sh: no test target {sorted(missing)} in the workspace")
print("\n".join(sorted(names - once)))' "${once[@]}")
[ ${#others[@]} -gt 0 ] || { echo "test.sh: cargo metadata listed no test targets"; exit 1; }
step "cargo test (release profile: closed-loop runs are long): libraries, binaries, ${#others[@]} test targets, doc tests"
cargo test --workspace --release --lib --bins "${others[@]/#/--test=}"
cargo test --workspace --release --doc

step "closed-loop margins (printed)"
log=target/closed-loop-tests.log
if ! cargo test --workspace --release --test closed_loop -- --nocapture --test-threads 1 \
    >"$log" 2>&1; then
    tail -n 80 "$log"
    echo "closed-loop tests FAILED (full output: $log)"
    exit 1
fi
grep -E '^(\||[a-z].*:$|  min|  max|  RMS|  constraints|physical @|test result)' "$log"

step "reliability: the bad-input matrix (FMI 2.0 and 3.0, cases per function), concurrency, numerics"
log=target/reliability-tests.log
if ! cargo test --workspace --release --test bad_input \
    --test reliability_concurrency --test reliability_numerics -- --nocapture --test-threads 2 \
    >"$log" 2>&1; then
    tail -n 80 "$log"
    echo "reliability tests FAILED (full output: $log)"
    exit 1
fi
grep -E '^([A-Za-z].*: [0-9]+ cases$|  fmi[23]|HydraulicServo: [0-9]+ steps|.*bit-identical|statics in)' "$log"

step "build the FMUs ($platforms; FMI 2.0: linux64 + win64 in target/fmu, aarch64 in target/fmu-aarch64; FMI 3.0: all in target/fmu3; real release profile)"
cargo run --release -p build-fmu -- --platforms "$platforms" --out target/fmu

step "reliability: valgrind memcheck of the C ABI (scripts/memcheck.sh)"
# memcheck of the shipped linux64 library, as build-fmu just built and packed it
if ! command -v valgrind >/dev/null; then
    $ci && { echo "valgrind missing under CI=true (scripts/system-deps.sh installs it)"; exit 1; }
    echo "SKIPPED: valgrind not installed: no memcheck of the C ABI (sudo bash scripts/system-deps.sh adds it)"
else
MEMCHECK_LIB=target/release/libservo_fmu.so MEMCHECK_ROUNDS=${MEMCHECK_ROUNDS:-3} \
    MEMCHECK_STEPS=${MEMCHECK_STEPS:-200} bash scripts/memcheck.sh
fi

step "reliability: short fuzz runs (scripts/fuzz.sh; nightly + cargo-fuzz)"
# a rustup toolchain, not a system package: skipped without it, also under CI
if cargo +nightly --version >/dev/null 2>&1; then
    FUZZ_SECONDS=${FUZZ_SECONDS:-10} bash scripts/fuzz.sh
else
    echo "SKIPPED: no nightly toolchain: no fuzz runs (rustup toolchain install nightly adds it)"
fi

step "python environment"
bash scripts/python-env.sh

# The Python tests and the cross-platform tests run side by side: each is mostly one process
# at a time (fmpy, a master, wine, qemu), so together they fill the two cores. The cross
# tests build their own archives (target/fmu-cross*) so that neither rewrites what the other
# reads; their output is printed when both are done.
if $cross; then
    step "python tests, and beside them the cross platforms: win64 under wine, aarch64 under qemu (scripts/cross-test.sh)"
    cross_log=target/cross-test.log
    CROSS_FMU_DIR=target/fmu-cross bash scripts/cross-test.sh >"$cross_log" 2>&1 &
    cross_pid=$!
else
    step "python tests"
    echo "SKIPPED: the cross platforms (win64 under wine, aarch64 under qemu): cross toolchain not installed (see above)"
fi
py_rc=0
.venv/bin/python -m pytest -q -rs --durations=12 tests/python || py_rc=$?
cross_rc=0
if $cross; then
    wait "$cross_pid" || cross_rc=$?
    printf -- '\n-- cross platforms (scripts/cross-test.sh; log %s)\n' "$cross_log"
    cat "$cross_log"
fi
[ "$py_rc" = 0 ] || { echo "python tests FAILED (exit $py_rc)"; exit 1; }
[ "$cross_rc" = 0 ] || { echo "cross-platform tests FAILED (exit $cross_rc)"; exit 1; }
