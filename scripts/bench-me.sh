#!/usr/bin/env bash
# Model Exchange cost through the C ABI (benches/me_harness.c, dlopen of the FMU binary):
# ns per fmi2GetDerivatives and per solver call group SetTime + SetContinuousStates +
# GetDerivatives + GetEventIndicators, best of 5 runs. Figures only; nothing asserts a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release --lib -q
lib="$root/target/release/libservo_fmu.so"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -Wall -Werror -o "$work/me_harness" benches/me_harness.c -ldl
printf '%-18s %6s %4s %22s %18s\n' model states ind "GetDerivatives [ns]" "call group [ns]"
for model in HydraulicServo TvblfController ServoLoop PaperExample; do
  read -r guid nx nz < <(python3 - "$root/modelDescription/$model.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
nx = sum(1 for v in md.iter("Real") if v.get("derivative") is not None)
print(md.get("guid"), nx, md.get("numberOfEventIndicators"))
PY
)
  read -r d g < <("$work/me_harness" "$lib" "$guid" "$nx" "$nz" 20000 2>/dev/null)
  printf '%-18s %6s %4s %22s %18s\n' "$model" "$nx" "$nz" "$d" "$g"
done
