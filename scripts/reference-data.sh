#!/usr/bin/env bash
# Regenerates the committed reference trajectories of tests/closed_loop_reference.rs:
# servo-sim's CSV columns every 0.5 s over 0..50 s (the last row is the final state) for
# the paper, physical and physical-gaussian presets. Run only when a change of results is
# intended (and say so in the commit); the test then compares against the new values.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release -q -p servo-model --bin servo-sim
for preset in paper physical physical-gaussian; do
  target/release/servo-sim --preset "$preset" --every 0.5 \
    --out "servo-model/tests/data/reference-$preset.csv" >/dev/null
done
