#!/usr/bin/env bash
# FMI layer cost: ns per fmi2DoStep + fmi2GetReal(all outputs) through the C ABI (native
# harness, dlopen of the FMU binary), its FMI 3.0 twin fmi3DoStep + fmi3GetFloat64(all
# outputs) (benches/ffi3_harness.c, same library, same models) with the ratio 3.0 / 2.0, and
# the same models stepped directly in Rust (cargo bench --bench fmu_direct). Each harness
# prints the median of 5 runs; the 2.0 and 3.0 harnesses run alternately, $rounds times per
# model, and the table shows the lowest median of each (load on a shared machine only adds).
# Figures only; nothing asserts a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release --lib -q
lib="$root/target/release/libservo_fmu.so"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -Wall -Werror -o "$work/harness" benches/ffi_harness.c -ldl
gcc -O2 -Wall -Werror -o "$work/harness3" benches/ffi3_harness.c -ldl
rounds=3
# "TOKEN STEP TRUE_VR VR..." of a model description (2.0: GUID and the Real outputs; 3.0:
# instantiationToken and the Float64 outputs)
args() {
  python3 - "$1" <<'PY'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
step = {"PaperExample": "1e-3"}.get(md.get("modelName"), "1e-4")
if md.get("fmiVersion") == "2.0":
    token = md.get("guid")
    vars_ = list(md.iter("ScalarVariable"))
    vrs = [v.get("valueReference") for v in vars_
           if v.get("causality") == "output" and v.find("Real") is not None]
else:
    token = md.get("instantiationToken")
    vars_ = list(md.find("ModelVariables"))
    vrs = [v.get("valueReference") for v in vars_
           if v.tag == "Float64" and v.get("causality") == "output"]
# the controller alone runs with an external (zero) reference so that its constant
# inputs stay inside the barriers
true_vr = next((v.get("valueReference") for v in vars_
                if v.get("name") == "reference.external"), "-1")
if md.get("modelName") != "TvblfController":
    true_vr = "-1"
print(token, step, true_vr, " ".join(vrs))
PY
}
ns() { # harness TOKEN STEP TRUE_VR VR...: ns per step (empty if the harness failed; the
  # failure is recorded and ends the script with an error)
  local h=$1 token=$2 step=$3 true_vr=$4 out
  shift 4
  if ! out=$("$h" "$lib" "$token" "$step" "$n" "$true_vr" "$@" 2>>"$work/stderr"); then
    echo "$(basename "$h") failed for token $token" >>"$work/failed"
  fi
  awk '/ns_per_step/ {print $2}' <<<"$out"
}
lowest() { printf '%s\n' "$@" | awk 'NF && ($1 < m || m == "") {m = $1} END {print m == "" ? "-" : m}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {if (a + 0 > 0 && b + 0 > 0) printf "%.2f", b / a; else print "-"}'; }
printf '%-18s %8s %7s %15s %15s %8s\n' model "step [s]" steps "FMI 2.0 ns/step" "FMI 3.0 ns/step" "3.0/2.0"
for model in HydraulicServo TvblfController ServoLoop PaperExample; do
  args "$root/modelDescription/$model.xml" > "$work/$model.args"
  args "$root/modelDescription/fmi3/$model.xml" > "$work/$model.args3"
  read -r guid step true_vr vrs < "$work/$model.args"
  read -r token _ true_vr3 vrs3 < "$work/$model.args3"
  n=200000
  t2=() t3=()
  for _ in $(seq "$rounds"); do
    # shellcheck disable=SC2086
    t2+=("$(ns "$work/harness" "$guid" "$step" "$true_vr" $vrs)")
    # shellcheck disable=SC2086
    t3+=("$(ns "$work/harness3" "$token" "$step" "$true_vr3" $vrs3)")
  done
  a=$(lowest "${t2[@]}") b=$(lowest "${t3[@]}")
  printf '%-18s %8s %7s %15s %15s %8s\n' "$model" "$step" "$n" "$a" "$b" "$(ratio "$a" "$b")"
done
echo
echo "same models stepped directly in Rust (no FMI layer):"
cargo bench -q --bench fmu_direct

# Instruction counts (callgrind: deterministic, unlike times on a shared machine): what the
# FMI layer itself costs per call, i.e. fmi2DoStep minus the model's do_step and fmi2GetReal
# minus the reads through the variable table, and the same for fmi3DoStep and fmi3GetFloat64.
if command -v valgrind >/dev/null 2>&1 && command -v callgrind_annotate >/dev/null 2>&1; then
  echo
  echo "instructions per step (callgrind, 20000 steps x 5 runs; FMI 2.0 / FMI 3.0 harness):"
  printf '%-18s %4s %10s %12s %12s %12s\n' model FMI DoStep "model step" "Get all" "table reads"
  for model in HydraulicServo TvblfController ServoLoop PaperExample; do
    for v in 2 3; do
      if [ "$v" = 2 ]; then h="$work/harness" a="$work/$model.args"; else h="$work/harness3" a="$work/$model.args3"; fi
      read -r token step true_vr vrs < "$a"
      # shellcheck disable=SC2086
      valgrind --tool=callgrind --callgrind-out-file="$work/$model.$v.cg" "$h" "$lib" \
        "$token" "$step" 20000 "$true_vr" $vrs >/dev/null 2>&1 ||
        echo "$model FMI $v.0 harness failed under callgrind" >>"$work/failed"
      callgrind_annotate --inclusive=yes "$work/$model.$v.cg" 2>/dev/null | python3 -c '
import re, sys
cost = {}
for line in sys.stdin:
    m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+\S*?:(.*?) \[", line)
    if m:
        cost.setdefault(m.group(2).strip(), int(m.group(1).replace(",", "")))
def get(pat):
    return next((v for k, v in cost.items() if re.search(pat, k)), 0) / 1e5
v = sys.argv[2]
step, getter = ("fmi2DoStep", "fmi2GetReal") if v == "2" else ("fmi3DoStep", "fmi3GetFloat64")
print("%-18s %4s %10.0f %12.0f %12.0f %12.0f" % (sys.argv[1], v + ".0", get("^%s$" % step),
      get(r"DynModel>::do_step$"), get("^%s$" % getter), get(r"DynModel>::get_reals$")))
' "$model" "$v"
    done
  done
fi

# a harness that failed is an error, not a row of dashes
if [ -s "$work/failed" ]; then
  echo "bench-ffi.sh: harness failures:" >&2
  sort -u "$work/failed" >&2
  [ -s "$work/stderr" ] && sed 's/^/  /' "$work/stderr" | sort -u | head -20 >&2
  exit 1
fi
