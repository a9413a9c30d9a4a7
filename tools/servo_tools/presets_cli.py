"""servo-preset: the presets as parameter sets (servo_tools.presets), applied in one command.

    servo-preset list
    servo-preset show PRESET MODEL [--fmpy-args]
    servo-preset run PRESET [ServoLoop|PaperExample|split] [--master fmpy|libcosim|ecos]
                     [--stop-time 2] [--step 1e-3] [--fmu-dir target/fmu] [--out FILE.csv]
                     [--set NAME=VALUE ...] [--verbose]
    servo-preset ssp PRESET OUT.ssp [ServoLoop|PaperExample|split] [--fmu-dir ...]
    servo-preset generate [--check]

`run` applies the preset's .ssv and simulates: one FMU (ServoLoop, PaperExample) with
fmpy's simulate_fmu, or libcosim / ecos on an .ssp of that FMU whose parameter binding is
the preset's set; the split pair (HydraulicServo + TvblfController) with fmpy (the Python
Jacobi master over fmpy's FMU2Slave), libcosim or ecos on the pair's .ssp with the preset's
bindings. It prints a labelled summary (constraint margins, max |z1|, RMS z1 over the last
10 s, max |u|). `--fmu-dir target/fmu3` runs the FMI 3.0 archives with fmpy. `show
--fmpy-args` prints the set as `--start-values` arguments of the fmpy command line:
`fmpy simulate ServoLoop.fmu --start-values $(servo-preset show physical-gaussian ServoLoop
--fmpy-args)`.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

from . import cosim, ssp
from .cli import parse_value
from .paper_figures import write_csv
from .presets import (DIR, PRESETS, NotExpressible, available, generate, simulate, ssv_path,
                      system_values, values)
from .ssv import fmt_value, read_ssv_types
from .system import default_fmu_dir

# what a single loop FMU's run records, and the controller's monitors of the split pair
LOOP_OUTPUTS = ["x1", "z1", "z2", "z3", "ka1", "ka2", "ka3", "u", "constraints_ok"]
PAIR = ["z1", "z2", "z3", "ka1", "ka2", "ka3", "u", "constraints_ok"]
# the FMU units of z1..z3 and the factor to the printed ones (positions in mm)
SCALE = {"PaperExample": (1.0, ("mm", "mm/s", "mm/s^2")),
         "ServoLoop": (1e3, ("mm", "mm/s", "mm/s^2")),
         "split": (1e3, ("mm", "mm/s", "mm/s^2"))}


def default_target(preset):
    models = available()[preset]
    return "PaperExample" if "PaperExample" in models else "ServoLoop"


def summary_lines(t, get, target):
    """Labelled figures of a run: get(name) -> array of z1..z3, ka1..ka3, u, constraints_ok."""
    f, units = SCALE[target]
    t = np.asarray(t, dtype=float)
    lines = []
    for i in (1, 2, 3):
        m = float(np.min(np.asarray(get(f"ka{i}")) - np.abs(np.asarray(get(f"z{i}")))))
        lines.append(f"  min over t of k_a{i} - |z{i}| = {f * m:.6g} {units[i - 1]}")
    z1 = np.asarray(get("z1"), dtype=float)
    lines.append(f"  max |z1| = {f * float(np.max(np.abs(z1))):.6g} mm")
    t_end = float(t[-1])
    t0 = max(0.0, t_end - 10.0)
    tail = t >= t0 - 1e-12
    rms = float(np.sqrt(np.mean(z1[tail] ** 2)))
    lines.append(f"  RMS z1 over {t0:g}..{t_end:g} s = {f * rms:.6g} mm")
    lines.append(f"  max |u| = {float(np.max(np.abs(np.asarray(get('u'))))):.6g} V")
    ok = bool(np.all(np.asarray(get("constraints_ok")) != 0))
    lines.append(f"  constraints_ok throughout: {'yes' if ok else 'no'}")
    return lines


def _overrides(items, ap):
    out = {}
    for item in items or []:
        name, sep, text = item.partition("=")
        if not sep:
            ap.error(f"--set {item!r} is not of the form NAME=VALUE (split: inst.NAME=VALUE)")
        out[name] = parse_value(text)
    return out


def _single_ssp(out, fmu, preset, overrides, stop_time):
    fmus = {"servo": str(fmu)}
    return ssp.write_ssp(out, fmus, [], {"servo": overrides} if overrides else None,
                         stop_time, preset=preset)


def _pair_overrides(flat):
    """{"plant.load.m": 30} -> {"plant": {"load.m": 30}}"""
    out = {}
    for key, value in flat.items():
        inst, dot, name = key.partition(".")
        if not dot or inst not in ("plant", "controller"):
            raise ValueError(f"--set {key}: the split pair's names are plant.NAME or "
                             "controller.NAME")
        out.setdefault(inst, {})[name] = value
    return out


def run(a, ap):
    fmu_dir = Path(a.fmu_dir)
    target = a.target or default_target(a.preset)
    n = int(round(a.stop_time / a.step))
    if n < 1:
        ap.error("--stop-time must be at least one --step")
    overrides = _overrides(a.set, ap)
    level = ("INFO", "info") if a.verbose else ("WARNING", "warn")
    print(f"preset {a.preset} on {target}, {a.master}, 0..{a.stop_time:g} s at "
          f"h = {a.step:g} s", flush=True)
    if target != "split":
        fmu = fmu_dir / f"{target}.fmu"
        if a.master == "fmpy":
            res = simulate(a.preset, fmu, overrides, stop_time=a.stop_time,
                           output_interval=a.step, output=LOOP_OUTPUTS)
            t, get = res["time"][1:], (lambda name: res[name][1:])
            if a.out:
                write_csv(res, a.out)
        else:
            with tempfile.TemporaryDirectory() as tmp:
                path = _single_ssp(Path(tmp) / f"{target}.ssp", fmu, a.preset, overrides,
                                   a.stop_time)
                fmus = {"servo": str(fmu)}
                rec = [("servo", name) for name in LOOP_OUTPUTS]
                if a.master == "libcosim":
                    r = cosim.run_libcosim_file(path, fmus, a.step, n, rec, kind="ssp",
                                                log_level=level[0])
                else:
                    r = cosim.run_ecos_ssp(path, fmus, a.step, n, rec,
                                           parameter_set=ssp.PARAMETER_SET, log_level=level[1])
            t, get = r.time, (lambda name: r[("servo", name)])
    else:
        try:
            over = _pair_overrides(overrides)
        except ValueError as e:
            ap.error(str(e))
        fmus, conns = cosim.servo_system(fmu_dir)
        rec = [("controller", name) for name in PAIR]
        if a.master == "fmpy":
            sv = system_values(a.preset, fmus)
            for inst, vals in over.items():
                sv.setdefault(inst, {}).update(vals)
            r = cosim.run_python(fmus, conns, a.step, n, rec, start_values=sv, progress=True)
        else:
            with tempfile.TemporaryDirectory() as tmp:
                path = ssp.write_ssp(Path(tmp) / "split.ssp", fmus, conns, over, a.stop_time,
                                     preset=a.preset)
                if a.master == "libcosim":
                    r = cosim.run_libcosim_file(path, fmus, a.step, n, rec, kind="ssp",
                                                log_level=level[0])
                else:
                    r = cosim.run_ecos_ssp(path, fmus, a.step, n, rec,
                                           parameter_set=ssp.PARAMETER_SET, log_level=level[1])
        t, get = r.time, (lambda name: r[("controller", name)])
    for line in summary_lines(t, get, target):
        print(line)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="servo-preset", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="the presets and the FMUs each has a parameter set for")
    sh = sub.add_parser("show", help="a preset's parameter set for one FMU")
    sh.add_argument("preset", choices=PRESETS)
    sh.add_argument("model")
    sh.add_argument("--fmpy-args", action="store_true",
                    help="as NAME VALUE pairs for `fmpy simulate --start-values`")
    r = sub.add_parser("run", help="apply a preset and simulate")
    r.add_argument("preset", choices=PRESETS)
    r.add_argument("target", nargs="?", choices=["ServoLoop", "PaperExample", "split"],
                   help="the FMU, or the split pair (default: ServoLoop; PaperExample for paper)")
    r.add_argument("--master", choices=["fmpy", "libcosim", "ecos"], default="fmpy")
    r.add_argument("--fmu-dir", default=str(default_fmu_dir()))
    r.add_argument("--stop-time", type=float, default=2.0)
    r.add_argument("--step", type=float, default=1e-3,
                   help="communication step (fmpy on one FMU: the output interval) [s]")
    r.add_argument("--out", help="fmpy on one FMU: write the result CSV here")
    r.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE",
                   help="values on top of the preset (split pair: plant.NAME, controller.NAME)")
    r.add_argument("--verbose", action="store_true", help="libcosim/ecos at info level")
    s = sub.add_parser("ssp", help="an .ssp of the FMU or the split pair with the preset's bindings")
    s.add_argument("preset", choices=PRESETS)
    s.add_argument("out")
    s.add_argument("target", nargs="?", choices=["ServoLoop", "PaperExample", "split"],
                   default="split")
    s.add_argument("--fmu-dir", default=str(default_fmu_dir()))
    s.add_argument("--stop-time", type=float, default=5.0)
    g = sub.add_parser("generate", help="rewrite the .ssv files from servo-sim --parameters")
    g.add_argument("--check", action="store_true",
                   help="write nothing; fail if the committed files differ from servo-sim's")
    a = ap.parse_args(argv)

    if a.cmd == "list":
        for preset, models in available().items():
            print(f"{preset:<18} {', '.join(models)}")
        print(f"(files: {DIR}/<preset>/<Model>.ssv)")
        return 0
    if a.cmd == "show":
        try:
            vals = values(a.preset, a.model)
        except KeyError as e:
            ap.error(str(e.args[0]))
        types = read_ssv_types(ssv_path(a.preset, a.model))
        if a.fmpy_args:
            print(" ".join(f"{k} {fmt_value(v, types[k])}" for k, v in vals.items()))
        else:
            for k, v in vals.items():
                print(f"{k} = {fmt_value(v, types[k])}")
        return 0
    if a.cmd == "run":
        if a.target and a.target != "split" and a.target not in available()[a.preset]:
            ap.error(f"preset {a.preset} has no parameter set for {a.target}")
        try:
            return run(a, ap)
        except (NotExpressible, KeyError) as e:
            print(f"servo-preset: {e.args[0] if e.args else e}", file=sys.stderr)
            return 2
    if a.cmd == "ssp":
        fmu_dir = Path(a.fmu_dir)
        if a.target == "split":
            fmus, conns = cosim.servo_system(fmu_dir)
            path = ssp.write_ssp(a.out, fmus, conns, None, a.stop_time, preset=a.preset)
        else:
            path = _single_ssp(a.out, fmu_dir / f"{a.target}.fmu", a.preset, None, a.stop_time)
        problems = ssp.validate_ssp(path)
        for p in problems:
            print("problem:", p)
        print(path)
        return 1 if problems else 0
    # generate
    if a.check:
        with tempfile.TemporaryDirectory() as tmp:
            written = generate(tmp, progress=sys.stderr.isatty())
            diff = [f"{p}/{m}.ssv" for p, ms in written.items() for m in ms
                    if ssv_path(p, m, tmp).read_bytes() != (ssv_path(p, m).read_bytes()
                                                             if ssv_path(p, m).is_file() else b"")]
            extra = [f"{p}/{m}.ssv" for p, ms in available().items() for m in ms
                     if m not in written[p]]
        for d in diff:
            print(f"differs from servo-sim: {d}")
        for d in extra:
            print(f"servo-sim refuses it now: {d}")
        print("presets up to date" if not diff + extra else "run `servo-preset generate`")
        return 1 if diff + extra else 0
    try:
        written = generate(progress=sys.stderr.isatty())
    except NotExpressible as e:  # cannot happen: generate skips these
        print(e, file=sys.stderr)
        return 2
    for p, ms in written.items():
        print(f"{p}: {', '.join(ms)}")
    return 0
