#!/usr/bin/env bash
# Regenerates the committed results of tests/python/test_reference_results.py: every default
# FMI 2.0 and FMI 3.0 archive's default experiment through the C ABI
# (tools/reference/results.c), the outputs every 0.5 s as hex floats and a digest of every
# output at every step, into tests/data/results/. Run only when a change of results is
# intended (and say so in the commit); the test then compares against the new values.
#
#   bash scripts/reference-results.sh [FMU2_DIR FMU3_DIR]   (default: build the archives)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
if [[ $# -eq 2 ]]; then
  fmu2=$1 fmu3=$2
else
  cargo run --release -q -p build-fmu -- --out target/fmu --platforms linux64 >/dev/null
  fmu2=target/fmu fmu3=target/fmu3
fi
"${PYTHON:-$root/.venv/bin/python}" tests/python/test_reference_results.py --write tests/data/results "$fmu2" "$fmu3"
