#!/usr/bin/env bash
# Exact instruction counts per RK4 step (callgrind): every configuration is run twice with
# different step counts and the totals are subtracted, so that start-up, the loop's
# construction and the final sample cancel:  (I(N2) - I(N1)) / (N2 - N1).
#
#   bash scripts/callgrind-step.sh            # bench rows, servo-sim end to end, FMUs
#   bash scripts/callgrind-step.sh bench      # only the closed-loop bench rows
#   bash scripts/callgrind-step.sh sim        # only servo-sim
#   bash scripts/callgrind-step.sh fmu        # only fmi2DoStep of ServoLoop / PaperExample
#
# Rows:
# - `cargo bench -p servo-model --bench closed_loop` configurations (paper, physical, physical with
#   Gaussian networks of 1, 16, 64, 256 nodes): instructions per ClosedLoop::step_to;
# - servo-sim end to end (the summary sampled at every step; without --out, and with the CSV
#   every 0.01 s written to /dev/null) for paper and physical: instructions per solver step
#   of the whole program;
# - fmi2DoStep of ServoLoop and PaperExample through the C ABI (benches/ffi_harness.c,
#   dlopen of the release library), one internal step per call and the default output
#   interval 1e-2 s: instructions per fmi2DoStep (inclusive), and per internal step.
# Figures only; nothing asserts a count. Needs valgrind; instruction counts do not depend
# on the machine's load (they do depend on the compiler and libm version).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
what=${1:-all}
command -v valgrind >/dev/null || { echo "valgrind not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# total instructions of a command under callgrind
total() {
  local out="$work/cg.$RANDOM"
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >/dev/null 2>&1
  awk '/^(summary|totals):/ {print $2; exit}' "$out"
}
# per-step figure of two totals
per() { python3 -c "import sys; a,b,n1,n2=map(float,sys.argv[1:]); print('%.0f' % ((b-a)/(n2-n1)))" "$@"; }

if [[ $what == all || $what == bench ]]; then
  cargo bench -p servo-model --bench closed_loop --no-run -q 2>/dev/null
  bench=$(cargo bench -p servo-model --bench closed_loop --no-run --message-format=json 2>/dev/null |
    python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "closed_loop":
        print(m["executable"])')
  echo "instructions per RK4 step, cargo bench -p servo-model --bench closed_loop configurations (callgrind):"
  printf '%-32s %14s\n' configuration "instr/step"
  for cfg in "paper (1e-3 s)|paper (|2000|6000" "physical (1e-4 s)|physical (|2000|6000" \
    "physical, Gaussian n = 1|n = 1\$|2000|6000" "physical, Gaussian n = 16|n = 16\$|1000|3000" \
    "physical, Gaussian n = 64|n = 64\$|500|1500" "physical, Gaussian n = 256|n = 256\$|200|600"; do
    IFS='|' read -r label filter n1 n2 <<<"$cfg"
    a=$(total "$bench" --quick --steps "$n1" "$filter")
    b=$(total "$bench" --quick --steps "$n2" "$filter")
    printf '%-32s %14s\n' "$label" "$(per "$a" "$b" "$n1" "$n2")"
  done
fi

if [[ $what == all || $what == sim ]]; then
  cargo build --release -q -p servo-model --bin servo-sim
  echo
  echo "servo-sim end to end (summary at every step; with and without the CSV every 0.01 s):"
  printf '%-32s %14s %14s\n' preset "no CSV" "CSV /dev/null"
  for cfg in "paper|1e-3|2|6" "physical|1e-4|0.2|0.6"; do
    IFS='|' read -r preset step s1 s2 <<<"$cfg"
    n1=$(python3 -c "print(round($s1/$step))")
    n2=$(python3 -c "print(round($s2/$step))")
    a=$(total target/release/servo-sim --preset "$preset" --stop "$s1")
    b=$(total target/release/servo-sim --preset "$preset" --stop "$s2")
    c=$(total target/release/servo-sim --preset "$preset" --stop "$s1" --out /dev/null)
    d=$(total target/release/servo-sim --preset "$preset" --stop "$s2" --out /dev/null)
    printf '%-32s %14s %14s\n' "$preset" "$(per "$a" "$b" "$n1" "$n2")" "$(per "$c" "$d" "$n1" "$n2")"
  done
fi

if [[ $what == all || $what == fmu ]]; then
  command -v callgrind_annotate >/dev/null || { echo "callgrind_annotate not found" >&2; exit 1; }
  cargo build --release --lib -q
  lib="$root/target/release/libservo_fmu.so"
  gcc -O2 -Wall -Werror -o "$work/harness" benches/ffi_harness.c -ldl
  # inclusive cost of fmi2DoStep in a callgrind run of the harness (5 runs of n steps)
  dostep() {
    local out="$work/cg.$RANDOM"
    valgrind --tool=callgrind --callgrind-out-file="$out" "$work/harness" "$@" >/dev/null 2>&1
    # (awk reads to the end: exiting early could end callgrind_annotate by SIGPIPE, a
    # failure under pipefail)
    callgrind_annotate --inclusive=yes "$out" 2>/dev/null |
      awk '/ [^ ]*:fmi2DoStep \[/ && !f {gsub(",", "", $1); print $1; f = 1}'
  }
  echo
  echo "fmi2DoStep through the C ABI (callgrind, inclusive):"
  printf '%-14s %10s %10s %16s %16s\n' model "interval" "internal" "instr/DoStep" "instr/int. step"
  for model in ServoLoop PaperExample; do
    read -r guid internal vrs < <(python3 - "$root/modelDescription/$model.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
step = {"PaperExample": "1e-3"}.get(md.get("modelName"), "1e-4")
vrs = [v.get("valueReference") for v in md.iter("ScalarVariable")
       if v.get("causality") == "output" and v.find("Real") is not None]
print(md.get("guid"), step, " ".join(vrs))
PY
)
    for interval in "$internal" 1e-2; do
      sub=$(python3 -c "print(round($interval/$internal))")
      if [[ $sub == 1 ]]; then n1=1000; n2=3000; else n1=$((20000 / sub)); n2=$((60000 / sub)); fi
      # shellcheck disable=SC2086
      a=$(dostep "$lib" "$guid" "$interval" "$n1" -1 $vrs)
      # shellcheck disable=SC2086
      b=$(dostep "$lib" "$guid" "$interval" "$n2" -1 $vrs)
      d=$(per "$a" "$b" "$((5 * n1))" "$((5 * n2))")
      printf '%-14s %10s %10s %16s %16s\n' "$model" "$interval" "$internal" "$d" \
        "$(python3 -c "print(round($d/$sub))")"
    done
  done
fi
