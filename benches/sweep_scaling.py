#!/usr/bin/env python3
"""Scaling of the Monte Carlo sweep (servo-sweep, servo_tools.sweep) with the number of Dask workers.

Runs the same sweep (same seed, same design) on a LocalCluster with 1 worker and with 2
workers (or --workers LIST), prints the throughput in simulations/s and the speed-up over
the first entry, and checks that every run produced exactly the same records (the sweep's
reproducibility promise).

    .venv/bin/python benches/sweep_scaling.py --fmu target/fmu/ServoLoop.fmu
    .venv/bin/python benches/sweep_scaling.py --fmu ... --samples 200 --stop-time 10 --repeat 3

The time measured is from the first submitted task to the last result (cluster start-up is
reported separately); each worker's one-off FMU extraction and instantiation are inside it.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from pathlib import Path

from servo_tools.sweep import runner, sampling, simulate

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "ServoLoop.fmu"))
    p.add_argument("--samples", type=int, default=200)
    p.add_argument("--stop-time", type=float, default=10.0)
    p.add_argument("--output-interval", type=float, default=1e-2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", default="1,2", help="comma-separated worker counts (default 1,2)")
    p.add_argument("--repeat", type=int, default=1, help="runs per worker count; the best is reported")
    p.add_argument("--target", type=float, default=1.7, help="speed-up expected of the last entry")
    p.add_argument("--no-calibrate", action="store_true",
                   help="skip the check of how many cores the machine really gives (pure-Python CPU loops)")
    a = p.parse_args(argv)

    md = simulate.read_model(a.fmu)
    ranges = sampling.default_ranges(simulate.nominal_values(md))
    names = [v.name for v in ranges]
    values = sampling.design(ranges, a.samples, a.seed, "lhs")
    counts = [int(w) for w in a.workers.split(",")]

    print(f"{md.modelName}: {a.samples} samples, 0..{a.stop_time:g} s at {a.output_interval:g} s "
          f"(internal step {simulate.nominal_values(md).get('solver.step', float('nan')):g} s); "
          f"{os.cpu_count()} cores, {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    if not a.no_calibrate:
        cap = _capacity(max(counts))
        print(f"machine check: {max(counts)} parallel pure-Python CPU loops ran {cap:.2f}x as fast as 1 "
              f"(the ceiling for any speed-up right now; < {max(counts)} means other load or shared cores)")
    # interleaved (1, 2, 1, 2, ...) so that load from other processes hits every count alike
    runs = {w: [] for w in counts}
    reference = None
    load_before = _load()
    for _ in range(a.repeat):
        for w in counts:
            t0 = time.perf_counter()
            with runner.dask_client(None, w) as client:
                startup = time.perf_counter() - t0
                res = runner.run_sweep(client, a.fmu, names, values, a.stop_time, a.output_interval)
            runs[w].append((res, startup + res.setup_seconds))
            if reference is None:
                reference = res.records
            elif not _same(reference, res.records):
                print(f"ERROR: the records with {w} workers differ from the first run", file=sys.stderr)
                return 1
    rows = []
    for w in counts:
        res, _ = min(runs[w], key=lambda r: r[0].wall_seconds)
        n_ok = sum(r["ok"] for r in res.records)
        per_sim = statistics.median(t["seconds"] for t in res.timings)
        cpu_sim = statistics.median(t["cpu_seconds"] for t in res.timings)
        cores = sum(t["cpu_seconds"] for t in res.timings) / res.wall_seconds
        startup = statistics.median(s for _, s in runs[w])
        rows.append((w, res.wall_seconds, a.samples / res.wall_seconds, per_sim, cpu_sim, cores, startup, n_ok))
    print(f"load average (1 min) before: {load_before}, after: {_load()}")

    base = rows[0][2]
    print(f"{'workers':>7} {'wall [s]':>9} {'sims/s':>8} {'speed-up':>9} {'median s/sim':>13} "
          f"{'cpu s/sim':>10} {'cores used':>11} {'startup [s]':>12} {'ok':>5}")
    for w, wall, rate, per_sim, cpu_sim, cores, startup, n_ok in rows:
        print(f"{w:>7} {wall:>9.2f} {rate:>8.2f} {rate / base:>9.2f} {per_sim:>13.4f} {cpu_sim:>10.4f} "
              f"{cores:>11.2f} {startup:>12.2f} {n_ok:>5}")
    print("(median s/sim: wall clock per simulation inside a worker; cpu s/sim: that thread's CPU time. "
          "A wall time well above the CPU time means the worker waited for a core, i.e. other load; "
          "cores used = the workers' simulation CPU time / wall time.)")
    print("records identical across worker counts: yes")
    speedup = rows[-1][2] / base
    verdict = "meets" if speedup >= a.target else "BELOW"
    print(f"speed-up {rows[-1][0]} vs {rows[0][0]} workers: {speedup:.2f}x ({verdict} the {a.target:g}x target)")
    return 0


_BURN = "import time\nt = time.perf_counter()\nx = 0\nfor i in range(8_000_000): x += i\nprint(time.perf_counter() - t)"


def _capacity(k: int) -> float:
    """Throughput of k concurrent CPU-bound processes relative to one (k = ideal)."""
    import subprocess

    def run(n):
        t0 = time.perf_counter()
        ps = [subprocess.Popen([sys.executable, "-c", _BURN], stdout=subprocess.DEVNULL) for _ in range(n)]
        for q in ps:
            q.wait()
        return time.perf_counter() - t0

    one = min(run(1) for _ in range(2))
    many = min(run(k) for _ in range(2))
    return k * one / many


def _load() -> str:
    try:
        return f"{os.getloadavg()[0]:.2f}"
    except OSError:
        return "n/a"


def _same(a, b) -> bool:
    import math

    if len(a) != len(b):
        return False
    for ra, rb in zip(a, b):
        if ra.keys() != rb.keys():
            return False
        for k in ra:
            x, y = ra[k], rb[k]
            if isinstance(x, float) and math.isnan(x) and isinstance(y, float) and math.isnan(y):
                continue
            if x != y:
                return False
    return True


if __name__ == "__main__":
    sys.exit(main())
