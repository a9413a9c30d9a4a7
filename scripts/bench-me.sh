#!/usr/bin/env bash
# Model Exchange cost through the C ABI (benches/me_harness.c, dlopen of the FMU binary):
# ns per fmi2GetDerivatives, per solver call group SetTime + SetContinuousStates +
# GetDerivatives + GetEventIndicators, and per Jacobian column (fmi2GetDirectionalDerivative
# of all state derivatives along one state), best of 5 runs. Figures only; nothing asserts
# a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release --lib -q
lib="$root/target/release/libservo_fmu.so"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -Wall -Werror -o "$work/me_harness" benches/me_harness.c -ldl
printf '%-18s %6s %4s %22s %18s %20s\n' model states ind "GetDerivatives [ns]" "call group [ns]" "Jacobian column [ns]"
for model in HydraulicServo TvblfController ServoLoop PaperExample; do
  read -r guid nx nz vs vd < <(python3 - "$root/modelDescription/$model.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
ders = [v for v in md.iter("ScalarVariable") if v.find("Real") is not None and v.find("Real").get("derivative") is not None]
nx = len(ders)
# value references: the first state's (its derivative names it, 1-based index) and the first derivative's
svs = md.find("ModelVariables").findall("ScalarVariable")
state_vr = svs[int(ders[0].find("Real").get("derivative")) - 1].get("valueReference")
print(md.get("guid"), nx, md.get("numberOfEventIndicators"), state_vr, ders[0].get("valueReference"))
PY
)
  read -r d g j < <("$work/me_harness" "$lib" "$guid" "$nx" "$nz" 20000 "$vs" "$vd" 2>/dev/null)
  printf '%-18s %6s %4s %22s %18s %20s\n' "$model" "$nx" "$nz" "$d" "$g" "$j"
done
