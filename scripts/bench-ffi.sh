#!/usr/bin/env bash
# FMI layer cost: ns per fmi2DoStep + fmi2GetReal(all outputs) through the C ABI (native
# harness, dlopen of the FMU binary) next to the same model stepped directly in Rust
# (cargo bench --bench fmu_direct). Figures only; nothing asserts a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release --lib -q
lib="$root/target/release/libservo_fmu.so"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -Wall -Werror -o "$work/harness" benches/ffi_harness.c -ldl
printf '%-18s %10s %8s %14s\n' model "step [s]" steps "C ABI ns/step"
for model in HydraulicServo TvblfController ServoLoop PaperExample; do
  read -r guid step true_vr vrs < <(python3 - "$root/modelDescription/$model.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
step = {"PaperExample": "1e-3"}.get(md.get("modelName"), "1e-4")
vrs = [v.get("valueReference") for v in md.iter("ScalarVariable")
       if v.get("causality") == "output" and v.find("Real") is not None]
# the controller alone runs with an external (zero) reference so that its constant
# inputs stay inside the barriers
true_vr = next((v.get("valueReference") for v in md.iter("ScalarVariable")
                if v.get("name") == "reference.external"), "-1")
if md.get("modelName") != "TvblfController":
    true_vr = "-1"
print(md.get("guid"), step, true_vr, " ".join(vrs))
PY
)
  n=200000
  # shellcheck disable=SC2086
  ns=$("$work/harness" "$lib" "$guid" "$step" "$n" "$true_vr" $vrs 2>/dev/null | awk '/ns_per_step/ {print $2}')
  printf '%-18s %10s %8s %14s\n' "$model" "$step" "$n" "$ns"
done
echo
echo "same models stepped directly in Rust (no FMI layer):"
cargo bench -q --bench fmu_direct
