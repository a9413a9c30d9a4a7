#!/usr/bin/env bash
# The FMUs where they will run: win64 under wine (headless), aarch64 Linux under qemu-aarch64.
#  1. builds the archives of every platform (target/fmu: linux64 + win64, target/fmu-aarch64)
#  2. tests/cross/test_cross.py: one C harness (gcc, mingw, aarch64 gcc) loads each FMU's
#     binary from the unzipped archive: exports, full lifecycle, bad-input subset, and the
#     default experiment of ServoLoop and PaperExample (0..50 s) compared with linux64
#     (aarch64 bit-identical, win64 to a stated tolerance)
#  3. the FMI-layer Rust tests (lib unit tests + FMI integration tests) built for win64 and
#     run under wine (and, with CROSS_RUST_TESTS_AARCH64=1, for aarch64 under qemu: the
#     cargo runners of .cargo/config.toml)
# Needs scripts/cross-toolchain.sh (run here; idempotent; without it and without root the
# script says SKIPPED and succeeds, except under CI=true) and the Python venv.
#   CROSS_RUST_TESTS=0 skips step 3 (it then says so).
#   CROSS_FMU_DIR=DIR puts the archives of step 1 in DIR and DIR-aarch64 (default
#   <target>/fmu): test.sh runs this script beside the Python tests, which read <target>/fmu.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
sub() { printf -- '-- %s\n' "$*"; }
tdir=${CARGO_TARGET_DIR:-$root/target}
fmu_dir=${CROSS_FMU_DIR:-$tdir/fmu}

if ! bash scripts/cross-toolchain.sh --check >/dev/null && [ "${CI:-}" != true ] &&
    [ "$(id -u)" -ne 0 ] && ! { command -v sudo >/dev/null && sudo -n true 2>/dev/null; }; then
    echo "SKIPPED: cross toolchain not installed and not root: no win64/aarch64 tests under wine and qemu (sudo bash scripts/cross-toolchain.sh adds it)"
    exit 0
fi
bash scripts/cross-toolchain.sh
# one persistent wineserver for every wine program of this run (see scripts/cross-wine.sh)
export WINEPREFIX=${WINEPREFIX:-$tdir/wine}
bash scripts/cross-wine.sh --server-start
trap 'bash scripts/cross-wine.sh --server-stop' EXIT
sub "FMUs for linux64, win64 and aarch64"
cargo run --release -q -p build-fmu -- --platforms linux64,win64,aarch64 --out "$fmu_dir"

sub "harness under wine and qemu vs linux64 (tests/cross/test_cross.py)"
[ -x .venv/bin/python ] || bash scripts/python-env.sh
log="$tdir/cross-harness-tests.log"
if ! SERVO_FMU_DIR="$fmu_dir" .venv/bin/python -m pytest -q -rA -p no:cacheprovider \
        tests/cross >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "cross harness tests FAILED (full output: $log)"
    exit 1
fi
grep -E '^((linux64|win64|aarch64) [A-Za-z]+: |[0-9]+ passed)' "$log"

if [ "${CROSS_RUST_TESTS:-1}" = 0 ]; then
    echo "CROSS_RUST_TESTS=0: the Rust tests under wine and qemu were NOT run"
    exit 0
fi
# The FMI layer's unit tests and the integration tests that drive the C ABI. Release profile
# without fat LTO and with 16 codegen units: the test binaries get their own std and
# dependency builds anyway (cargo does not reuse the cdylib's), and this halves their build
# time; the numbers are the same. Their own target dir (<target>/cross-<platform>-tests): the
# archives' builds in <target>/cross-<platform> (build-fmu, also run by the Python tests beside
# this script) never wait on this build's lock.
rust_tests=(--lib --test fmi2_exports --test fmi3_exports --test fmi2_alloc)
# and the bad-input matrix of the FMI 2.0 face (its tests are under `fmi2::`; the FMI 3.0
# face runs natively only, as before)
matrix_tests=(--test bad_input -- fmi2::)
cross_cargo() { # platform triple subcommand args... (args may end in "-- test filters")
    local platform=$1 triple=$2 subcommand=$3; shift 3
    # as build-fmu does: the win64 std from source (rust-web-src)
    local extra=() boot=()
    [ "$platform" = win64 ] && extra=(-Zbuild-std=std,panic_unwind) boot=(RUSTC_BOOTSTRAP=1)
    env -u RUSTUP_TOOLCHAIN -u CARGO_TARGET_DIR RUSTC=/usr/bin/rustc "${boot[@]}" \
        CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
        /usr/bin/cargo "$subcommand" --release --target "$triple" \
        --target-dir "$tdir/cross-$platform-tests" "${extra[@]}" "$@"
}
# win64 by default (the FMI layer on another OS, C runtime and loader); aarch64 with
# CROSS_RUST_TESTS_AARCH64=1 (qemu translates every instruction: ~10 min on 2 cores; the
# aarch64 library itself is checked bit-identical through the harness above).
specs=(win64:x86_64-pc-windows-gnu)
[ "${CROSS_RUST_TESTS_AARCH64:-0}" = 1 ] && specs+=(aarch64:aarch64-unknown-linux-gnu)
for spec in "${specs[@]}"; do
    platform=${spec%%:*} triple=${spec#*:}
    sub "FMI-layer Rust tests on $platform ($triple, $( [ "$platform" = win64 ] && echo wine || echo qemu-aarch64))"
    log="$tdir/cross-$platform-tests.log"
    start=$(date +%s)
    if [ "$platform" = aarch64 ]; then
        # qemu translates every instruction (~30x): of the unit tests only the FMI layer's
        # (the models' long closed-loop tests are plain arithmetic, checked bit-identical
        # through the harness above)
        run() { cross_cargo "$platform" "$triple" test --lib -- fmi2:: fmi3:: &&
                cross_cargo "$platform" "$triple" test "${rust_tests[@]:1}" &&
                cross_cargo "$platform" "$triple" test "${matrix_tests[@]}"; }
    else
        run() { cross_cargo "$platform" "$triple" test "${rust_tests[@]}" &&
                cross_cargo "$platform" "$triple" test "${matrix_tests[@]}"; }
    fi
    if ! run >"$log" 2>&1; then
        grep -E '^(test .*FAILED|failures:|---- |thread .* panicked|error)' "$log" | head -40
        tail -n 20 "$log"
        echo "Rust tests on $platform FAILED (full output: $log)"
        exit 1
    fi
    grep -E '^(     Running|test result)' "$log" | sed 's/^ *//'
    echo "$platform Rust tests: $(( $(date +%s) - start )) s"
done
