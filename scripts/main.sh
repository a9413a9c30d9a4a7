#!/usr/bin/env bash
# The main job: the paper reproduction. On a fresh machine (Rust stable and Python 3 only; no
# root, no system packages): builds the four FMUs, FMI 2.0 in target/fmu and FMI 3.0 in
# target/fmu3, for linux64 and for every other platform whose cross toolchain is installed
# (win64 in the same archives, aarch64 in target/fmu-aarch64; build-fmu detects them and says
# in one line how to add the missing ones: scripts/cross-toolchain.sh, root and Debian),
# simulates PaperExample and ServoLoop through fmpy (0..50 s),
# writes the results to out/PaperExample.csv and out/ServoLoop.csv, draws the paper's
# Figures 1-6 for both into out/figures/, compares PaperExample with servo-sim --preset
# paper, and prints the constraint summary table (also in out/summary.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
step() { printf '\n== %s ==\n' "$*"; }

step "build the FMUs (FMI 2.0 in target/fmu, FMI 3.0 in target/fmu3; every platform whose toolchain is installed)"
# without --platforms build-fmu builds linux64 and each cross platform it finds a toolchain
# for, and prints one line naming the skipped ones and how to add them
cargo run --release -q -p build-fmu -- --out target/fmu

step "python environment"
bash scripts/python-env.sh

mkdir -p out/figures
step "servo-sim --preset paper (the same loop without the FMI layer, for comparison)"
cargo run --release -q -p servo-model --bin servo-sim -- --preset paper --out out/servo-sim-paper.csv --every 0.01

step "simulate PaperExample and ServoLoop through fmpy, draw Figures 1-6, summarize"
start=$(date +%s)
.venv/bin/servo-figures --fmu-dir target/fmu --out out --compare out/servo-sim-paper.csv
echo
echo "results: out/PaperExample.csv out/ServoLoop.csv out/servo-sim-paper.csv"
echo "figures: out/figures/ ($(ls out/figures/*.png | wc -l) PNG files)"
echo "simulation and figures took $(( $(date +%s) - start )) s"
