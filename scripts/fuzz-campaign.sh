#!/usr/bin/env bash
# Fuzz campaigns (outside CI): every fuzz target of fuzz/Cargo.toml (or the ones named) for
# a given time each, one after the other, with a corpus kept between campaigns and
# minimised after each run, and a table of executions, coverage and findings per target.
#
#   bash scripts/fuzz-campaign.sh --seconds 3600                 # every target, 1 h each
#   bash scripts/fuzz-campaign.sh --seconds 600 fmi_calls uri    # some targets
#   FUZZ_CAMPAIGN_DIR=/data/servo-fuzz bash scripts/fuzz-campaign.sh --seconds 3600
#
# Per target, in $FUZZ_CAMPAIGN_DIR (default target/fuzz-campaign):
#   corpus/<target>/     the kept corpus: grows over campaigns, minimised (cargo fuzz cmin)
#                        after each; seeded from fuzz/corpus/<target>/ (committed) and fresh
#                        FMU-state images (examples/fuzz_seeds.rs)
#   findings/<target>/   crash-*, timeout-*, oom-*, slow-unit-* inputs libFuzzer wrote
#   logs/<target>-<n>.log  libFuzzer's output per run
#   summary.md           the table printed at the end
# A finding ends libFuzzer's run; the script records it and restarts the target on the kept
# corpus until its time is used up (at most --max-findings restarts), so one finding does
# not end the campaign. Replay a finding with
#   cd fuzz && cargo +nightly fuzz run -O <target> <finding>
# and turn it into a regression test (tests/regression_fuzz.rs) and a seed in
# fuzz/corpus/<target>/ before fixing it. Exit status: 0 without findings, 1 with, 2 on
# a usage or setup error. Needs a nightly toolchain (rustup toolchain install nightly);
# cargo-fuzz is installed if missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

usage() { sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
secs=3600
max_findings=20
timeout=30
targets=()
while [ $# -gt 0 ]; do
    case "$1" in
        --seconds) secs=${2:?--seconds needs a value}; shift 2 ;;
        --max-findings) max_findings=${2:?--max-findings needs a value}; shift 2 ;;
        --timeout) timeout=${2:?--timeout needs a value}; shift 2 ;;
        -h|--help) usage ;;
        -*) echo "fuzz-campaign: unknown option $1" >&2; usage ;;
        *) targets+=("$1"); shift ;;
    esac
done
[[ "$secs" =~ ^[0-9]+$ ]] && [ "$secs" -gt 0 ] || { echo "fuzz-campaign: --seconds must be a positive integer" >&2; exit 2; }

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "fuzz-campaign: no nightly toolchain (rustup toolchain install nightly)" >&2
    exit 2
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked
fi

dir=${FUZZ_CAMPAIGN_DIR:-$root/target/fuzz-campaign}
mkdir -p "$dir"/{corpus,findings,logs,seeds}
dir=$(cd "$dir" && pwd)

cd fuzz
known=$(cargo +nightly fuzz list)
[ ${#targets[@]} -gt 0 ] || mapfile -t targets <<<"$known"
for t in "${targets[@]}"; do
    grep -qx "$t" <<<"$known" || { echo "fuzz-campaign: no fuzz target $t (known: $(echo $known))" >&2; exit 2; }
done
cd "$root"
# fresh valid images of the current models as extra seeds (past the checksum)
cargo run -q --release --example fuzz_seeds -- "$dir/seeds" >/dev/null
cd fuzz
cargo +nightly fuzz build -O

# "#1234 DONE cov: 4450 ft: 12000 corp: 300/20Kb ..." -> the value after $2
last_field() { grep -E '^#[0-9]+' "$1" | tail -n 1 | grep -oE "$2 [0-9]+" | awk '{print $2}'; }
final_stat() { grep -oE "stat::$2: *[0-9]+" "$1" | tail -n 1 | awk -F: '{gsub(/ /, "", $NF); print $NF}'; }

summary="$dir/summary.md"
{
    echo "| target | seconds | runs | executions | exec/s | cov | ft | corpus (files, after cmin) | findings |"
    echo "|---|---|---|---|---|---|---|---|---|"
} >"$summary.rows"
total_findings=0
for t in "${targets[@]}"; do
    corpus="$dir/corpus/$t"
    found="$dir/findings/$t"
    mkdir -p "$corpus" "$found"
    seeds=("corpus/$t")
    [ -d "$dir/seeds/$t" ] && seeds+=("$dir/seeds/$t")
    echo "== $t: ${secs} s (corpus $corpus: $(find "$corpus" -type f | wc -l) files) =="
    start=$(date +%s)
    runs=0 execs=0 cov=0 ft=0 before=$(find "$found" -type f | wc -l)
    while :; do
        left=$(( secs - ($(date +%s) - start) ))
        [ "$left" -ge 5 ] || break
        runs=$((runs + 1))
        log="$dir/logs/$t-$runs.log"
        status=0
        cargo +nightly fuzz run -O "$t" "$corpus" "${seeds[@]}" -- \
            -max_total_time="$left" -timeout="$timeout" -rss_limit_mb=2048 \
            -print_final_stats=1 -artifact_prefix="$found/" >"$log" 2>&1 || status=$?
        n=$(final_stat "$log" number_of_executed_units); execs=$((execs + ${n:-0}))
        c=$(last_field "$log" cov:); [ -n "$c" ] && [ "$c" -gt "$cov" ] && cov=$c
        f=$(last_field "$log" ft:); [ -n "$f" ] && [ "$f" -gt "$ft" ] && ft=$f
        if [ "$status" -eq 0 ]; then
            break
        fi
        if ! grep -qE 'Test unit written to|SUMMARY: libFuzzer' "$log"; then
            tail -n 40 "$log"
            echo "fuzz-campaign: $t did not run (log: $log)" >&2
            exit 2
        fi
        grep -E 'ERROR: libFuzzer|SUMMARY|panicked at|Test unit written to' "$log" | head -n 4 | sed 's/^/  finding: /'
        [ "$(( $(find "$found" -type f | wc -l) - before ))" -lt "$max_findings" ] || break
    done
    elapsed=$(( $(date +%s) - start ))
    # slow units are reported but do not stop libFuzzer: count them from the logs too
    new=$(( $(find "$found" -type f | wc -l) - before ))
    total_findings=$((total_findings + new))
    echo "-- $t: cmin"
    cargo +nightly fuzz cmin -O "$t" "$corpus" -- -timeout="$timeout" -rss_limit_mb=2048 \
        >"$dir/logs/$t-cmin.log" 2>&1 || { tail -n 20 "$dir/logs/$t-cmin.log"; echo "fuzz-campaign: cmin of $t failed" >&2; exit 2; }
    files=$(find "$corpus" -type f | wc -l)
    rate=$(( elapsed > 0 ? execs / elapsed : 0 ))
    list=$(find "$found" -type f -newermt "@$start" -printf '%f ' 2>/dev/null || true)
    printf '%s: %d s, %d run(s), %d executions (%d/s), cov %d, ft %d, corpus %d files, %d finding(s) %s\n' \
        "$t" "$elapsed" "$runs" "$execs" "$rate" "$cov" "$ft" "$files" "$new" "$list"
    echo "| $t | $elapsed | $runs | $execs | $rate | $cov | $ft | $files | $new ${list:+($list)} |" >>"$summary.rows"
done
{
    echo "Fuzz campaign $(date -u +%Y-%m-%dT%H:%MZ), ${secs} s per target, $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
    echo "($(nproc) cores, $(cargo +nightly --version))"
    echo
    cat "$summary.rows"
} >"$summary"
rm -f "$summary.rows"
echo
cat "$summary"
echo
echo "findings: $dir/findings/<target>/; corpus: $dir/corpus/<target>/; this table: $summary"
[ "$total_findings" -eq 0 ]
