#!/usr/bin/env bash
# Model Exchange cost through the C ABI (benches/me_harness.c, dlopen of the FMU binary):
# ns per fmi2GetDerivatives, per solver call group SetTime + SetContinuousStates +
# GetDerivatives + GetEventIndicators, and per Jacobian column (fmi2GetDirectionalDerivative
# of all state derivatives along one state), best of 5 runs; beside each, its FMI 3.0 twin
# (benches/me3_harness.c: fmi3GetContinuousStateDerivatives, the same group with
# fmi3GetEventIndicators, fmi3GetDirectionalDerivative) and the ratio 3.0 / 2.0. The 2.0 and
# 3.0 harnesses run alternately, $rounds times per model; the table shows the lowest of each.
# The FMI 3.0 instance's numbers of states and event indicators are its own
# (fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators), not the XML's; its
# Jacobian column is along the first scalar state of the 3.0 XML ("-": every state is an
# array). Figures only; nothing asserts a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release --lib -q
lib="$root/target/release/libservo_fmu.so"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gcc -O2 -Wall -Werror -o "$work/me_harness" benches/me_harness.c -ldl
gcc -O2 -Wall -Werror -o "$work/me3_harness" benches/me3_harness.c -ldl
rounds=3
n=20000
lowest() { printf '%s\n' "$@" | awk '$1 != "-" && NF && ($1 < m || m == "") {m = $1} END {print m == "" ? "-" : m}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {if (a + 0 > 0 && b + 0 > 0) printf "%.2f", b / a; else print "-"}'; }
printf '%-16s %9s %7s | %-24s | %-24s | %-26s\n' "" "" "" "GetDerivatives [ns]" "call group [ns]" "Jacobian column [ns]"
printf '%-16s %9s %7s | %8s %8s %6s | %8s %8s %6s | %9s %9s %6s\n' model "states" ind \
  2.0 3.0 ratio 2.0 3.0 ratio 2.0 3.0 ratio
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
  # FMI 3.0: "TOKEN KNOWN_VR NSENS UNKNOWN_VR...": the derivatives of <ModelStructure>'s
  # <ContinuousStateDerivative> (their `derivative` attribute is the state's value
  # reference), the known the first state without <Dimension> (an array counts per its
  # size: the product of its dimensions, a `start` or a structural parameter's start)
  read -r token known nsens unknowns < <(python3 - "$root/modelDescription/fmi3/$model.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
md = ET.parse(sys.argv[1]).getroot()
by_vr = {v.get("valueReference"): v for v in md.find("ModelVariables")}
def size(v):
    n = 1
    for d in v.findall("Dimension"):
        s = d.get("start")
        if s is None:
            p = by_vr.get(d.get("valueReference"))
            s = p.get("start") if p is not None else None
        if s is None:
            return None
        n *= int(s.split()[0])
    return n
ders = [by_vr[e.get("valueReference")] for e in md.find("ModelStructure").findall("ContinuousStateDerivative")]
sizes = [size(d) for d in ders]
if None in sizes:  # a size not known from the XML: the scalar derivatives only
    ders = [d for d, s in zip(ders, sizes) if s == 1]
    sizes = [1] * len(ders)
known = next((by_vr[d.get("derivative")].get("valueReference") for d in ders
              if by_vr[d.get("derivative")].find("Dimension") is None), "-1")
print(md.get("instantiationToken"), known, sum(sizes), " ".join(d.get("valueReference") for d in ders))
PY
)
  echo "$guid $nx $nz $vs $vd" > "$work/$model.me2"
  echo "$token $known $nsens $unknowns" > "$work/$model.me3"
  d2=() g2=() j2=() d3=() g3=() j3=()
  nx3=- nz3=-
  for _ in $(seq "$rounds"); do
    read -r d g j < <("$work/me_harness" "$lib" "$guid" "$nx" "$nz" "$n" "$vs" "$vd" 2>>"$work/stderr" ||
      { echo "$model FMI 2.0 harness failed" >>"$work/failed"; echo "- - -"; })
    d2+=("$d") g2+=("$g") j2+=("$j")
    # shellcheck disable=SC2086
    read -r nx3 nz3 d g j < <("$work/me3_harness" "$lib" "$token" "$n" "$known" "$nsens" $unknowns 2>>"$work/stderr" ||
      { echo "$model FMI 3.0 harness failed" >>"$work/failed"; echo "- - - - -"; })
    d3+=("$d") g3+=("$g") j3+=("$j")
  done
  D2=$(lowest "${d2[@]}") G2=$(lowest "${g2[@]}") J2=$(lowest "${j2[@]}")
  D3=$(lowest "${d3[@]}") G3=$(lowest "${g3[@]}") J3=$(lowest "${j3[@]}")
  printf '%-16s %9s %7s | %8s %8s %6s | %8s %8s %6s | %9s %9s %6s\n' "$model" "$nx/$nx3" "$nz/$nz3" \
    "$D2" "$D3" "$(ratio "$D2" "$D3")" "$G2" "$G3" "$(ratio "$G2" "$G3")" "$J2" "$J3" "$(ratio "$J2" "$J3")"
done
echo "(states, ind: FMI 2.0 XML / FMI 3.0 instance; ratio: 3.0 / 2.0)"

# Instruction counts (callgrind: deterministic, unlike times on a shared machine): each
# export's inclusive cost per call, from the harness's numbers of calls (N = $cn, 5 runs:
# SetTime and GetEventIndicators 5 N, SetContinuousStates 5 N + 5, GetDerivatives 10 N,
# i.e. the mean of the loop alone and the group's calls, the Jacobian column 5 N / 10).
# 2.0 and 3.0 follow the same trajectory, so a difference is the FMI layer's.
if command -v valgrind >/dev/null 2>&1 && command -v callgrind_annotate >/dev/null 2>&1; then
  cn=2000
  echo
  echo "instructions per call (callgrind, N = $cn x 5 runs; GetDerivatives: mean of both loops):"
  printf '%-16s %4s %8s %8s %15s %12s %16s\n' model FMI SetTime SetStates GetDerivatives EventInd "Jacobian column"
  for model in HydraulicServo TvblfController ServoLoop PaperExample; do
    read -r guid nx nz vs vd < "$work/$model.me2"
    read -r token known nsens unknowns < "$work/$model.me3"
    valgrind --tool=callgrind --callgrind-out-file="$work/$model.2.cg" "$work/me_harness" "$lib" \
      "$guid" "$nx" "$nz" "$cn" "$vs" "$vd" >/dev/null 2>&1 || echo "$model FMI 2.0 harness failed under callgrind" >>"$work/failed"
    # shellcheck disable=SC2086
    valgrind --tool=callgrind --callgrind-out-file="$work/$model.3.cg" "$work/me3_harness" "$lib" \
      "$token" "$cn" "$known" "$nsens" $unknowns >/dev/null 2>&1 || echo "$model FMI 3.0 harness failed under callgrind" >>"$work/failed"
    for v in 2 3; do
      callgrind_annotate --inclusive=yes --threshold=100 "$work/$model.$v.cg" 2>/dev/null | python3 -c '
import re, sys
cost = {}
for line in sys.stdin:
    m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+\S*?:(.*?) \[", line)
    if m:
        cost.setdefault(m.group(2).strip(), int(m.group(1).replace(",", "")))
v, n = sys.argv[2], int(sys.argv[3])
der = "GetDerivatives" if v == "2" else "GetContinuousStateDerivatives"
def per(name, calls):
    c = cost.get("fmi" + v + name)
    return "%.0f" % (c / calls) if c else "-"
print("%-16s %4s %8s %8s %15s %12s %16s" % (sys.argv[1], v + ".0", per("SetTime", 5 * n),
      per("SetContinuousStates", 5 * n + 5), per(der, 10 * n), per("GetEventIndicators", 5 * n),
      per("GetDirectionalDerivative", 5 * (n // 10))))
' "$model" "$v" "$cn"
    done
  done
fi

# fmpy's CVode (dense Jacobian by differences, fmpy's default tolerance) over 0..50 s of the
# loops from the FMI 2.0 archives (target/fmu: sized for the default grid, the plant's states
# and 3 weights) and the FMI 3.0 ones (target/fmu3: the structural grid), side by side, best
# of $cvode_rounds wall-clock runs each, and the 2.0 / 3.0 ratio. Needs .venv
# (scripts/python-env.sh) and builds the linux64 archives if they are stale. Figures only.
if [ -x "$root/.venv/bin/python" ]; then
  cargo run --release -q -p build-fmu -- --platforms linux64 --out "$root/target/fmu" >/dev/null
  cvode_rounds=${CVODE_ROUNDS:-3}
  echo
  echo "fmpy CVode, 0..50 s, best of $cvode_rounds ($(date -u +%Y-%m-%d)):"
  "$root/.venv/bin/python" - "$root/target/fmu" "$root/target/fmu3" "$cvode_rounds" <<'PY'
import sys, time
from fmpy import read_model_description, simulate_fmu
d2, d3, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
print("%-14s %7s %7s | %9s %9s %6s | %s" % ("model", "states2", "states3", "2.0 [s]", "3.0 [s]", "ratio", "2.0 run ends at"))
for model in ("ServoLoop", "PaperExample"):
    row = []
    for d in (d2, d3):
        path = f"{d}/{model}.fmu"
        best, end = None, None
        for _ in range(rounds):
            t0 = time.perf_counter()
            r = simulate_fmu(path, fmi_type="ModelExchange", solver="CVode", stop_time=50.0,
                             output_interval=0.01, output=["constraints_ok"])
            dt = time.perf_counter() - t0
            best = dt if best is None else min(best, dt)
            end = (r["time"][-1], bool(r["constraints_ok"].all()))
        row.append((best, end))
    md2 = read_model_description(f"{d2}/{model}.fmu")
    n2 = md2.numberOfContinuousStates
    n3 = "grid"  # FMI 3.0: 5 + 3 x net.grid1 net.grid2 net.grid3 (8 by default)
    (t2, e2), (t3, _) = row
    print("%-14s %7d %7s | %9.3f %9.3f %6.2f | t = %g s, constraints_ok %s" % (
        model, n2, n3, t2, t3, t2 / t3, e2[0], "= 1 throughout" if e2[1] else "= 0 somewhere"))
PY
fi

# a harness that failed is an error, not a row of dashes
if [ -s "$work/failed" ]; then
  echo "bench-me.sh: harness failures:" >&2
  sort -u "$work/failed" >&2
  [ -s "$work/stderr" ] && sed 's/^/  /' "$work/stderr" | sort -u | head -20 >&2
  exit 1
fi
