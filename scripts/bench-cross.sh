#!/usr/bin/env bash
# Benchmark (figures only, nothing asserted): ns per closed-loop step of ServoLoop through the
# C ABI (fmi2DoStep(1e-4 s) = one plant+controller step, + fmi2GetReal of every output) on
# each platform, with tests/cross/harness.c loading the binary from the unzipped archive:
# linux64 natively, win64 under wine, aarch64 under qemu-aarch64 (user-mode emulation: the
# wine and qemu figures are indicative only; wine runs the x86_64 code natively but through
# its own loader and msvcrt, qemu translates every aarch64 instruction).
#   BENCH_STEPS=200000 bash scripts/bench-cross.sh     (archives from build-fmu --platforms)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tdir=${CARGO_TARGET_DIR:-$root/target}
fmu=${SERVO_FMU_DIR:-$tdir/fmu}
n=${BENCH_STEPS:-200000}
model=ServoLoop
bash scripts/cross-toolchain.sh >/dev/null
if [ ! -f "$fmu/$model.fmu" ] || [ ! -f "$fmu-aarch64/$model-aarch64-linux.fmu" ]; then
    cargo run --release -q -p build-fmu -- --platforms linux64,win64,aarch64 --out "$fmu"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
src=tests/cross/harness.c
flags=(-std=c11 -O2 -Wall -Wextra -Werror)
gcc "${flags[@]}" -o "$work/h-linux64" "$src" -ldl -lm
x86_64-w64-mingw32-gcc "${flags[@]}" -static -o "$work/h-win64.exe" "$src"
aarch64-linux-gnu-gcc "${flags[@]}" -o "$work/h-aarch64" "$src" -ldl -lm
python3 -m zipfile -e "$fmu/$model.fmu" "$work/linux64"
python3 -m zipfile -e "$fmu-aarch64/$model-aarch64-linux.fmu" "$work/aarch64"
winpath() { echo "Z:$(echo "$1" | tr / '\\')"; }
xml="$work/linux64/modelDescription.xml"
printf '%-9s %-28s %14s %14s\n' platform "runs as" "wall ns/step" "CPU ns/step"
for p in linux64 win64 aarch64; do
    case $p in
        linux64) how=native; cmd=("$work/h-linux64" bench "$work/linux64/binaries/linux64/$model.so" "$xml") ;;
        win64) how="wine (indicative)"
            cmd=(bash scripts/cross-wine.sh "$work/h-win64.exe" bench
                 "$(winpath "$work/linux64/binaries/win64/$model.dll")" "$(winpath "$xml")") ;;
        aarch64) how="qemu-aarch64 (indicative)"
            cmd=(qemu-aarch64 "$work/h-aarch64" bench "$work/aarch64/binaries/aarch64-linux/$model.so"
                 "$work/aarch64/modelDescription.xml") ;;
    esac
    steps=$n
    [ "$p" = aarch64 ] && steps=$(( n / 10 > 1000 ? n / 10 : 1000 ))
    read -r wall cpu < <("${cmd[@]}" 1e-4 "$steps" 2>/dev/null | tr -d '\r' |
        awk '/^ns_per_step/ {print $2, $4}') || true
    printf '%-9s %-28s %14s %14s\n' "$p" "$how" "${wall:-FAILED}" "${cpu:-FAILED}"
done
echo "($model, fmi2DoStep of 1e-4 s + fmi2GetReal of every output; median of 5 runs of" \
     "$n steps, qemu $(( n / 10 > 1000 ? n / 10 : 1000 )); CPU = the process's user+system" \
     "time, less disturbed than wall time on a shared machine)"
