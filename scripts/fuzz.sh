#!/usr/bin/env bash
# Short libFuzzer runs of every fuzz target in fuzz/ (cargo-fuzz, nightly toolchain).
#   FUZZ_SECONDS=60 bash scripts/fuzz.sh            # all targets, 60 s each (default)
#   FUZZ_SECONDS=600 bash scripts/fuzz.sh uri       # one target, longer
# Seeds come from fuzz/corpus/<target>/ (committed, small); inputs the fuzzer finds go to
# target/fuzz-corpus/<target>/ (not committed). A crash, panic, failed assertion or an input
# that runs longer than 30 s fails the script; libFuzzer's final line (executions, cov:,
# exec/s) is printed for every target. Skipped (exit 0) without a nightly toolchain.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
secs=${FUZZ_SECONDS:-60}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fmi_calls me_calls fmi3_calls deserialize deserialize_payload uri)

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "fuzz: no nightly toolchain (rustup toolchain install nightly): skipped"
    exit 0
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked
fi

# fresh valid images of the current models as extra seeds (past the checksum); the seed
# generator needs no fat LTO (the same settings as scripts/test.sh's other release builds)
CARGO_PROFILE_RELEASE_LTO=${CARGO_PROFILE_RELEASE_LTO:-false} \
    CARGO_PROFILE_RELEASE_CODEGEN_UNITS=${CARGO_PROFILE_RELEASE_CODEGEN_UNITS:-16} \
    cargo run -q --release --example fuzz_seeds -- "$root/target/fuzz-corpus" >/dev/null

cd fuzz
cargo +nightly fuzz build -O
for t in "${targets[@]}"; do
    work="$root/target/fuzz-corpus/$t"
    log="$root/target/fuzz-$t.log"
    mkdir -p "$work"
    echo "== fuzz $t (${secs} s) =="
    if ! cargo +nightly fuzz run -O "$t" "$work" "corpus/$t" -- \
        -max_total_time="$secs" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 >"$log" 2>&1; then
        tail -n 60 "$log"
        echo "fuzz $t FAILED (log: $log; reproducer in fuzz/artifacts/$t/)"
        exit 1
    fi
    grep -E '^#[0-9]+' "$log" | tail -n 1
    grep -E 'stat::number_of_executed_units|stat::peak_rss_mb' "$log" | tr '\n' ' '
    echo
done
