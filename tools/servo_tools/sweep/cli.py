"""Monte Carlo parameter sweep of an FMI 2.0 Co-Simulation FMU (the closed loop ServoLoop)
on Dask: one simulation per sample through fmpy, each worker reusing one extracted FMU and
one FMU2Slave instance (fmi2Reset between samples).

    servo-sweep --fmu target/fmu/ServoLoop.fmu --samples 200 --out results.csv
    servo-sweep --fmu ... --samples 1000 --scheduler tcp://10.0.0.5:8786 --out r.csv
    servo-sweep --fmu ... --vary load.m=20:60 --vary solver.step=1e-3:1e-3 ...

Writes results.csv (deterministic: same seed => same file for any worker count),
results.timing.csv (wall clock per sample), results.png and results.summary.txt, and prints
the summary table. See docs/sweep.md.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from . import report, runner, sampling, simulate


def parse_args(argv=None):
    p = argparse.ArgumentParser(
        description="Monte Carlo parameter sweep of an FMI 2.0 CS FMU on Dask",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=(
            "default ranges (unless --no-defaults): +-30 %% around the FMU's start values of "
            "load.m, oil.Bv, valve.Kf, supply.Ps; disturbance.w_amp from 0 to 3x its start value.\n"
            "--vary forms: NAME=LO:HI (absolute; LO=HI fixes it), NAME=P%% (+-P %% around the "
            "start value), NAME=*A:B (A..B times the start value). A --vary for a default "
            "parameter replaces its range; others are added."
        ),
    )
    p.add_argument("--fmu", required=True, help="the .fmu file (e.g. target/fmu/ServoLoop.fmu)")
    p.add_argument("--samples", "-n", type=int, required=True, help="number of samples N")
    p.add_argument("--out", required=True, help="results CSV; the PNG etc. are written next to it")
    p.add_argument("--scheduler", help="address of an existing Dask scheduler (tcp://host:8786); "
                   "default: start a LocalCluster on this machine")
    p.add_argument("--workers", type=int, default=None,
                   help="LocalCluster worker processes (1 thread each); default: the number of cores")
    p.add_argument("--seed", type=int, default=0, help="seed of numpy's Generator (default 0)")
    p.add_argument("--method", choices=sampling.METHODS, default="lhs",
                   help="lhs = Latin hypercube (default), random = independent uniform")
    p.add_argument("--vary", action="append", default=[], metavar="NAME=LO:HI",
                   help="a parameter range (repeatable)")
    p.add_argument("--no-defaults", action="store_true", help="vary only the --vary parameters")
    p.add_argument("--stop-time", type=float, default=10.0, help="simulated time per sample [s] (default 10)")
    p.add_argument("--output-interval", type=float, default=1e-2,
                   help="communication step: outputs are checked at these points [s] (default 0.01)")
    p.add_argument("--chunk", type=int, default=None,
                   help="samples per Dask task (default: about 8 tasks per worker thread)")
    p.add_argument("--no-plot", action="store_true", help="skip the PNG")
    p.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    a = p.parse_args(argv)
    if a.samples < 1:
        p.error("--samples must be >= 1")
    if a.workers is not None and a.workers < 1:
        p.error("--workers must be >= 1")
    if a.scheduler and a.workers is not None:
        p.error("--workers applies to the LocalCluster only; size an existing cluster with its `dask worker` commands")
    if not (a.stop_time > 0 and a.output_interval > 0):
        p.error("--stop-time and --output-interval must be > 0")
    if a.chunk is not None and a.chunk < 1:
        p.error("--chunk must be >= 1")
    return a


def prepare(a):
    """Model description, ranges and the design (all on the client, deterministic)."""
    if not os.path.isfile(a.fmu):
        raise SystemExit(f"error: no FMU at {a.fmu}")
    md = simulate.read_model(a.fmu)
    if md.coSimulation is None:
        raise SystemExit(f"error: {a.fmu} has no Co-Simulation interface")
    nominal = simulate.nominal_values(md)
    try:
        ranges = sampling.build_ranges(a.vary, nominal, use_defaults=not a.no_defaults)
        simulate.check_parameters(md, [v.name for v in ranges])
        values = sampling.design(ranges, a.samples, a.seed, a.method)
    except ValueError as e:
        raise SystemExit(f"error: {e}")
    return md, ranges, values


def main(argv=None) -> int:
    a = parse_args(argv)
    md, ranges, values = prepare(a)
    names = [v.name for v in ranges]
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    where = a.scheduler or f"LocalCluster, {a.workers or os.cpu_count()} worker processes"
    if not a.quiet:
        print(f"{md.modelName}: {a.samples} samples ({a.method}, seed {a.seed}), "
              f"0..{a.stop_time:g} s at {a.output_interval:g} s, on {where}", file=sys.stderr)
    with runner.dask_client(a.scheduler, a.workers) as client:
        res = runner.run_sweep(client, a.fmu, names, values, a.stop_time, a.output_interval,
                               chunk=a.chunk, progress=None if a.quiet else runner.progress_printer())
    report.write_csv(out, res.records, names)
    report.write_timing_csv(report.sidecar(out, ".timing.csv"), res.timings)
    summary = report.summarize(res.records)
    rate = len(res.records) / res.wall_seconds if res.wall_seconds > 0 else float("nan")
    text = report.summary_text(
        summary, ranges,
        extra=f"throughput: {rate:.2f} simulations/s on {res.n_threads} worker thread(s) "
              f"({res.wall_seconds:.2f} s for the samples, {res.setup_seconds:.2f} s setup)",
    )
    report.sidecar(out, ".summary.txt").write_text(text + "\n")
    if not a.no_plot:
        units = {v.name: v.unit for v in md.modelVariables if v.unit}
        report.plot(report.sidecar(out, ".png"), res.records, ranges,
                    title=f"{md.modelName} sweep", units=units)
    print(text)
    print(f"wrote {out}" + ("" if a.no_plot else f", {report.sidecar(out, '.png')}"), file=sys.stderr)
    return 0

