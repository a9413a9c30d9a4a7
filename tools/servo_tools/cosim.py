"""Co-simulation of the servo FMUs (and a load FMU, or a load written as a Python function)
under three masters, with one system description for all of them:

* libcosim through libcosimpy (``run_libcosim``),
* ecos through ecospy (``run_ecos``),
* a small Python master over ``fmpy.fmi2.FMU2Slave`` (``run_python``, defined in
  `python_master` and re-exported here), which either
  reproduces the fixed-step Jacobi scheme both third-party masters use (``scheme="jacobi"``)
  or couples without lag (``scheme="gauss-seidel"``: outputs read, fed through and applied at
  the start of each step, in the order the components are listed); optionally it also hands
  the inputs' time derivatives to the FMUs that can interpolate them (``derivatives=``:
  ``"backward"``, fmpy's way from known samples, or ``"output"``, the source's
  ``fmi2GetRealOutputDerivatives`` as OMSimulator's input extrapolation does).

A *system* is a dict ``{instance: fmu_path}``, a list of connections
``(src_instance, src_variable, dst_instance, dst_variable)``, and per-instance start values
``{instance: {variable: value}}``. Variables are addressed by name; value references and
types come from each FMU's modelDescription.xml.

What the Jacobi scheme means here (verified in tests/python/test_masters.py): every
component steps [t_k, t_k + h] with the inputs it was given after the previous step; after
the step each output is read once and written to the connected inputs. A direct-feedthrough
output (the controller's ``u``) is therefore read *before* its own inputs change, so the
plant applies over [t_k, t_k + h] the command computed from the measurements of t_{k-1}:
a one-step lag across the loop. libcosim's observer reports the values read after the step
(before the transfer); ecos's ``get_real`` reports the values after the transfer (the
controller's monitors then already see the new measurements). ``run_python`` records both
views ("pre" and "post").

The load hook: ``run_load_hook(F_load, h, t_end, master)`` runs the split pair with the
load F_load(t, x, v) given as a Python function (a `FunctionLoad`) under the Python
master's Jacobi or Gauss-Seidel coupling, with a progress bar, and ends cleanly where an
FMU stops the run (``Result.stopped_at``, ``Result.reason``: the FMU's message);
``describe_run`` and ``plot_load_run`` report it. docs/python-tools.md has the stiff-spring
example. The system's description (connections, `servo_system`, `variables`, `Result`)
lives in `system` and is re-exported here.
"""
from __future__ import annotations

import argparse
import ast
import os
import textwrap
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from .python_master import run_python
from .system import (LOAD_CONNECTIONS, MONITORS, SERVO_CONNECTIONS,  # noqa: F401  (re-exported)
                     FunctionLoad, Result, Variable, check_names, default_fmu_dir,
                     servo_system, variables)


# ---------------------------------------------------------------------------------------
# libcosim

def run_libcosim(fmus, connections, h, n, record, start_values=None, log_level="WARNING"):
    """Steps the system n times at h with libcosim's fixed-step algorithm and records the
    last-value observer after each step. Time in libcosim is integer nanoseconds: h must be
    a whole number of ns."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    check_names(fmus, connections, record, start_values)
    log_output_level(getattr(CosimLogLevel, log_level))
    h_ns = int(round(h * 1e9))
    if abs(h_ns * 1e-9 - h) > 1e-15:
        raise ValueError(f"step {h} s is not a whole number of nanoseconds")
    ex = CosimExecution.from_step_size(step_size=h_ns)
    idx = {inst: ex.add_local_slave(CosimLocalSlave(fmu_path=os.fspath(p), instance_name=inst))
           for inst, p in fmus.items()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    setter = {"Real": ex.real_initial_value, "Integer": ex.integer_initial_value,
              "Boolean": ex.boolean_initial_value, "String": ex.string_initial_value}
    for inst, vals in (start_values or {}).items():
        for name, value in vals.items():
            var = variables(fmus[inst])[name]
            if not setter[var.type](idx[inst], var.vr, value):
                raise RuntimeError(f"libcosim refused the initial value {inst}.{name} = {value}")
    connect = {"Real": ex.connect_real_variables, "Integer": ex.connect_integer_variables,
               "Boolean": ex.connect_boolean_variables}
    for src, sv, dst, dv in connections:
        a, b = variables(fmus[src])[sv], variables(fmus[dst])[dv]
        status = connect[a.type](idx[src], a.vr, idx[dst], b.vr)
        # libcosimpy returns the raw C status here: 0 is success
        if status != 0:
            raise RuntimeError(f"libcosim could not connect {src}.{sv} -> {dst}.{dv}")
    return _libcosim_steps(ex, obs, idx, fmus, h, n, record)


def _libcosim_steps(ex, obs, idx, fmus, h, n, record):
    getter = {"Real": obs.last_real_values, "Integer": obs.last_integer_values,
              "Boolean": obs.last_boolean_values}
    groups = {}
    for inst, name in record:
        var = variables(fmus[inst])[name]
        groups.setdefault((inst, var.type), []).append((name, var.vr))
    t = np.empty(n)
    vals = {key: np.empty(n) for key in record}
    for k in range(n):
        if not ex.step(1):
            raise RuntimeError(f"libcosim step {k} (t = {k * h} s) failed")
        t[k] = ex.status().current_time * 1e-9
        for (inst, typ), items in groups.items():
            got = getter[typ](idx[inst], [vr for _, vr in items])
            for (name, _), value in zip(items, got):
                vals[(inst, name)][k] = value
    return Result(t, vals)


def run_libcosim_file(path, fmus, h, n, record, kind="osp", log_level="WARNING"):
    """libcosim on a system file: ``kind="osp"`` an OspSystemStructure.xml
    (CosimExecution.from_osp_config_file), ``kind="ssp"`` an .ssp/.ssd
    (CosimExecution.from_ssp_file at the fixed step h). ``fmus`` ({instance: fmu_path})
    only serves to look up value references of the recorded variables."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(getattr(CosimLogLevel, log_level))
    if kind == "osp":
        ex = CosimExecution.from_osp_config_file(os.fspath(path))
    else:
        ex = CosimExecution.from_ssp_file(os.fspath(path), step_size=int(round(h * 1e9)))
    idx = {}
    for info in ex.slave_infos():
        name = info.name.decode() if isinstance(info.name, bytes) else info.name
        idx[name] = info.index
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    return _libcosim_steps(ex, obs, idx, fmus, h, n, record)


def run_ecos_ssp(path, fmus, h, n, record, parameter_set=None, log_level="warn"):
    """ecos on an .ssp (EcosSimulation(ssp_path=...)); SSV bindings apply only for the
    parameter set named here."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level(log_level)
    with EcosSimulation(ssp_path=os.fspath(path), step_size=h) as sim:
        return _ecos_steps(sim, parameter_set, fmus, n, record)


def _ecos_steps(sim, parameter_set, fmus, n, record):
    """Initializes an EcosSimulation, steps it n times and records after each step."""
    from ecospy import EcosLib

    if sim.init(parameter_set=parameter_set) is False:
        raise RuntimeError(f"ecos init failed: {EcosLib.get_last_error()}")
    t = np.empty(n)
    vals = {key: np.empty(n) for key in record}
    get = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}
    kinds = [(key, get[variables(fmus[key[0]])[key[1]].type], f"{key[0]}::{key[1]}")
             for key in record]
    for k in range(n):
        t[k] = sim.step(1)
        for key, g, ident in kinds:
            vals[key][k] = g(ident)
    sim.terminate()
    return Result(t, vals)


# ---------------------------------------------------------------------------------------
# ecos

def run_ecos(fmus, connections, h, n, record, start_values=None, log_level="warn"):
    """Steps the system n times at h with ecos and records ``get_real``/``get_bool`` after
    each step."""
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    check_names(fmus, connections, record, start_values)
    EcosLib.set_log_level(log_level)
    ss = EcosSimulationStructure()
    for inst, p in fmus.items():
        ss.add_model(inst, os.fspath(p))
    make = {"Real": ss.make_real_connection, "Integer": ss.make_int_connection,
            "Boolean": ss.make_bool_connection}
    for src, sv, dst, dv in connections:
        make[variables(fmus[src])[sv].type](f"{src}::{sv}", f"{dst}::{dv}")
    pset = None
    if start_values:
        params = {}
        for inst, vals in start_values.items():
            for name, value in vals.items():
                typ = variables(fmus[inst])[name].type
                params[f"{inst}::{name}"] = {"Real": float, "Integer": int,
                                             "Boolean": bool}[typ](value)
        ss.add_parameter_set("start", params)
        pset = "start"
    with EcosSimulation(structure=ss, step_size=h) as sim:
        return _ecos_steps(sim, pset, fmus, n, record)


def constraint_report(res: Result, post=False):
    """min over the run of k_ai - |z_i| (i = 1..3) from the controller's monitors, and
    whether constraints_ok stayed true."""
    vals = res.post if post else res.values
    margins = [float(np.min(vals[("controller", f"ka{i}")] - np.abs(vals[("controller", f"z{i}")])))
               for i in (1, 2, 3)]
    ok = bool(np.all(vals[("controller", "constraints_ok")] != 0))
    return margins, ok


def split_pair_run(fmu_dir, h, derivatives=None, scheme="jacobi", t_end=50.0, progress=None):
    """HydraulicServo + TvblfController with their defaults (the plant's flow error on)
    under ``run_python`` at communication step h over 0..t_end: ``(kept, t_stop,
    rms_z1, why)`` - whether every constraint held at every communication point (constraints_ok
    and no fmi2Discard), where the run stopped (t_end if it completed), and the RMS of the
    true tracking error x(t) - yd(t) = z1 + (x - x_meas) over 40..50 s [m] (NaN unless it
    completed), and the master's exception if one ended the run."""
    fmus, conns = servo_system(fmu_dir)
    n = int(round(t_end / h))
    rec = [("plant", "x"), ("controller", "z1"), ("controller", "x_meas"),
           ("controller", "constraints_ok")]
    try:
        r = run_python(fmus, conns, h, n, rec, scheme=scheme, derivatives=derivatives,
                       order=["controller", "plant"] if scheme == "gauss-seidel" else None,
                       progress=progress)
    except Exception as e:  # noqa: BLE001 - fmpy raises on the fmi2Discard of a crossing
        return False, float("nan"), float("nan"), str(e)
    ok = r[("controller", "constraints_ok")] != 0
    if not np.all(ok):
        return False, float(r.time[np.argmin(ok)]), float("nan"), ""
    e = r[("controller", "z1")] + r[("plant", "x")] - r[("controller", "x_meas")]
    tail = r.time > 40.0 + 1e-9
    return True, float(r.time[-1]), float(np.sqrt(np.mean(e[tail] ** 2))), ""


def split_pair_table(fmu_dir, derivatives, steps=(1e-3, 2e-3, 5e-3, 6e-3, 6.5e-3, 7e-3, 8e-3,
                                                   1e-2), scheme="jacobi", progress=None):
    """The README table's row for one way of handing derivatives over: per step
    (ascending) whether the pair kept its constraints, where it stopped, RMS z1 [mm].
    progress: a tqdm bar per run."""
    rows = []
    for h in steps:
        kept, t_stop, rms, why = split_pair_run(fmu_dir, h, derivatives, scheme,
                                                progress=progress)
        rows.append((h, kept, t_stop, rms * 1e3, why))
    return rows


# ---------------------------------------------------------------------------------------
# the split pair with a load given as a Python function

HOOK_RECORD = [("plant", "x"), ("plant", "v"), ("load", "F_load"), ("controller", "u"),
               ("controller", "z1"), ("controller", "z2"), ("controller", "z3"),
               ("controller", "ka1"), ("controller", "ka2"), ("controller", "ka3"),
               ("controller", "barrier_usage"), ("controller", "constraints_ok")]
MASTERS = {"jacobi": "Jacobi", "gauss-seidel": "Gauss-Seidel"}


def capacity(fmu_dir=None, start_values=None):
    """The actuator's capacity from HydraulicServo's parameters (with the overrides of
    ``start_values["plant"]``): {"A": piston area [m2], "Ps": supply pressure [Pa],
    "force": A (Ps - Pr), the largest force the cylinder can hold against a load [N],
    "u_max": the valve's command limit [V] (0: none)}."""
    path = Path(fmu_dir or default_fmu_dir()) / "HydraulicServo.fmu"
    md = read_model_description(os.fspath(path))
    p = {v.name: float(v.start) for v in md.modelVariables
         if v.causality == "parameter" and v.type == "Real"}
    p.update({k: float(v) for k, v in (start_values or {}).get("plant", {}).items()
              if k in p})
    return {"A": p["cylinder.A"], "Ps": p["supply.Ps"],
            "force": p["cylinder.A"] * (p["supply.Ps"] - p["supply.Pr"]),
            "u_max": p["valve.u_max"]}


def run_load_hook(F_load, h=1e-3, t_end=5.0, master="jacobi", fmu_dir=None,
                  start_values=None, record=None, progress=True, echo=False):
    """HydraulicServo + TvblfController (their defaults: the split preset, docs/model.md
    4.3) with the load F_load(t, x, v) [N] (a Python function; see `FunctionLoad` for its
    sign and timing) under the Python master at communication step h [s] over 0..t_end,
    ``master`` "jacobi" (libcosim's call sequence) or "gauss-seidel" (load, controller,
    plant: no lag). ``start_values``: {"plant"|"controller": {variable: value}}.

    Returns the `Result` of `run_python` (``record`` defaults to `HOOK_RECORD`: x, v,
    F_load, u, z_i, k_ai, barrier_usage, constraints_ok), ending where an FMU stopped the
    run: then ``stopped_at`` is the time and ``reason`` what the FMU said (the run never
    raises for a failed step). ``progress``: a tqdm bar over the steps. ``echo``: print
    the FMUs' log messages as they come (they are kept in ``messages`` either way)."""
    if master not in MASTERS:
        raise ValueError(f"master = {master!r}: one of {sorted(MASTERS)}")
    if not (h > 0 and t_end >= h):
        raise ValueError(f"need h > 0 and t_end >= h (h = {h}, t_end = {t_end})")
    load = F_load if isinstance(F_load, FunctionLoad) else FunctionLoad(F_load)
    fmus, conns = servo_system(fmu_dir or default_fmu_dir(), load)
    n = int(round(t_end / h))
    order = ["load", "controller", "plant"] if master == "gauss-seidel" else None
    res = run_python(fmus, conns, h, n, record or HOOK_RECORD, start_values=start_values,
                     scheme=master, order=order, progress=progress, echo=echo,
                     on_stop="return")
    res.log = (f"split pair + {load.name} under {MASTERS[master]} at h = {h:g} s over "
               f"0..{t_end:g} s")
    return res


def saturated_since(res: Result, u_max):
    """The time from which the valve command u stayed at its limit +-u_max to the end of
    the run (None: not saturated at the end, or no limit)."""
    u = res.values.get(("controller", "u"))
    if u is None or not len(u) or not u_max > 0:
        return None
    at = np.abs(u) >= u_max * (1.0 - 1e-9)
    if not at[-1]:
        return None
    first = len(at) - int(np.argmin(at[::-1])) if not np.all(at) else 0
    return float(res.time[first])


def describe_run(res: Result, fmu_dir=None, start_values=None) -> str:
    """Labelled lines about a run of `run_load_hook`: where it ended and why, the force
    and command it reached against the actuator's capacity (HydraulicServo's A (Ps - Pr)
    and u_max), and since when the command sat at its limit."""
    lines = [res.log or "run"]
    end = float(res.time[-1]) if len(res.time) else 0.0
    if res.completed:
        lines.append(f"completed: t = {end:g} s")
    else:
        lines.append(f"stopped by an FMU in the step from t = {res.stopped_at:g} s "
                     f"(the result holds 0..{end:g} s)")
        lines.append(f"reason: {res.reason}")
    vals = res.values
    for key, label, unit, f in ((("load", "F_load"), "max |F_load|", "N", 1.0),
                                (("controller", "u"), "max |u|", "V", 1.0),
                                (("plant", "x"), "max |x|", "mm", 1e3)):
        if key in vals and len(vals[key]):
            lines.append(f"{label} = {f * float(np.max(np.abs(vals[key]))):.6g} {unit}")
    cap = capacity(fmu_dir, start_values)
    lines.append(f"actuator capacity A (Ps - Pr) = {cap['force']:.6g} N, "
                 f"command limit u_max = {cap['u_max']:g} V")
    since = saturated_since(res, cap["u_max"])
    if since is not None:
        f_end = abs(float(vals[("load", "F_load")][-1])) if ("load", "F_load") in vals else 0.0
        lines.append(f"valve saturated: |u| = u_max from t = {since:g} s to the end; "
                     f"|F_load| = {f_end:.6g} N at the end"
                     + (" exceeds the capacity" if f_end > cap["force"] else ""))
    return "\n".join(lines)


def plot_load_run(res: Result, path, fmu_dir=None, start_values=None, title=None):
    """Four panels over time of a `run_load_hook` result: the rod position x [mm]; the
    load force F_load [N] against the cylinder's capacity +-A (Ps - Pr); the valve command
    u [V] against +-u_max; the barrier usage max_i |z_i|/k_ai (1 = a barrier). A stopped
    run is marked where it stopped, with the FMU's reason (first line). Returns path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cap = capacity(fmu_dir, start_values)
    t = res.time
    v = res.values
    fig, axes = plt.subplots(4, 1, figsize=(8, 8.5), sharex=True)
    axes[0].plot(t, 1e3 * v[("plant", "x")], "C0-", lw=1.0)
    axes[0].set_ylabel("rod position $x$ [mm]")
    axes[1].plot(t, v[("load", "F_load")], "C1-", lw=1.0, label="$F_{load}$")
    for sign in (1, -1):
        axes[1].axhline(sign * cap["force"], color="r", ls=":", lw=1.0,
                        label=r"$\pm A (P_s - P_r)$" if sign > 0 else None)
    axes[1].set_ylabel("load force $F_{load}$ [N]")
    axes[1].legend(loc="upper left", fontsize=8)
    axes[2].plot(t, v[("controller", "u")], "C2-", lw=1.0, label="$u$")
    if cap["u_max"] > 0:
        for sign in (1, -1):
            axes[2].axhline(sign * cap["u_max"], color="r", ls=":", lw=1.0,
                            label=r"$\pm u_{max}$" if sign > 0 else None)
    axes[2].set_ylabel("valve command $u$ [V]")
    axes[2].legend(loc="upper left", fontsize=8)
    axes[3].plot(t, v[("controller", "barrier_usage")], "C3-", lw=1.0)
    axes[3].axhline(1.0, color="r", ls=":", lw=1.0)
    axes[3].set_ylabel(r"$\max_i |z_i|/k_{ai}$ [-]")
    axes[3].set_xlabel("time $t$ [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        if not res.completed:
            ax.axvline(res.stopped_at, color="k", lw=0.8, ls="--")
    head = title or res.log or "split pair with a Python load"
    if res.completed:
        sub = f"completed to t = {float(t[-1]):g} s"
    else:
        sub = f"stopped in the step from t = {res.stopped_at:g} s: {short_reason(res.reason)}"
    fig.suptitle(textwrap.fill(head, 100) + "\n" + textwrap.fill(sub, 100), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def short_reason(reason: str) -> str:
    """The gist of an FMU's stop message for a figure title: its first line without the
    function/step prefix, up to the first parenthesis."""
    first = reason.splitlines()[0] if reason else "(no message)"
    if "stopped: " in first:
        first = first.split("stopped: ", 1)[1]
    return first.split(" (", 1)[0]


def load_function(expression: str):
    """F_load(t, x, v) from an expression in t, x, v (numpy as np), e.g. "1e5*x"."""
    tree = ast.parse(expression, "<F_load>", "eval")
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)} - {"np", "t", "x", "v"}
    code = compile(tree, "<F_load>", "eval")
    if names:
        raise ValueError(f"F_load expression {expression!r}: unknown names {sorted(names)} "
                         "(use t, x, v and np)")

    def f(t, x, v):
        return eval(code, {"__builtins__": {}, "np": np}, {"t": t, "x": x, "v": v})

    f.__name__ = f"F_load = {expression}"
    return f


def _quick_look(fmu_dir, verbose):
    """servo-cosim without options: 1 s of the split pair at 1e-4 s under libcosim and ecos,
    labelled."""
    f, c = servo_system(fmu_dir)
    runs = (("libcosim", lambda: run_libcosim(f, c, 1e-4, 10000, MONITORS,
                                              log_level="INFO" if verbose else "WARNING")),
            ("ecos", lambda: run_ecos(f, c, 1e-4, 10000, MONITORS,
                                      log_level="info" if verbose else "warn")))
    units = ("mm", "mm/s", "mm/s^2")
    for name, run in runs:
        r = run()
        margins, ok = constraint_report(r)
        print(f"{name}: HydraulicServo + TvblfController, h = 1e-4 s, t_end = "
              f"{float(r.time[-1]):g} s")
        for i, (m, u) in enumerate(zip(margins, units), start=1):
            print(f"  min over t of k_a{i} - |z{i}| = {1e3 * m:.6g} {u}")
        print(f"  constraints_ok throughout: {'yes' if ok else 'no'}", flush=True)


def main(argv=None) -> int:
    """servo-cosim: a quick look, plant + controller under libcosim and ecos; the README's
    step table; or the split pair with a load given as an expression."""
    ap = argparse.ArgumentParser(
        description="plant + controller co-simulated by libcosim and ecos (1 s at h = 1e-4 s): "
                    "the constraint margins; or, with --derivatives, the split pair's step "
                    "table; or, with --load, the split pair with a Python load F_load(t, x, v)")
    ap.add_argument("fmu_dir", nargs="?", default=str(default_fmu_dir()))
    ap.add_argument("--derivatives", choices=["none", "backward", "output"],
                    help="instead: the split pair over 0..50 s under the Python Jacobi "
                         "master at 1 ... 10 ms with these input derivatives (README table)")
    ap.add_argument("--scheme", choices=list(MASTERS), default="jacobi",
                    help="the Python master's coupling (--derivatives, --load)")
    ap.add_argument("--load", metavar="EXPR",
                    help="instead: the split pair with the load F_load = EXPR [N] in t [s], "
                         "x [m], v [m/s] (e.g. '1e5*x', a 1e5 N/m spring)")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step for --load [s]")
    ap.add_argument("--stop-time", type=float, default=5.0, help="end time for --load [s]")
    ap.add_argument("--plot", help="with --load: write the run's figure here (PNG)")
    ap.add_argument("--verbose", action="store_true",
                    help="libcosim and ecos at info level, the FMUs' messages as they come "
                         "(default: warnings only)")
    a = ap.parse_args(argv)
    if a.load:
        try:
            f = load_function(a.load)
        except (SyntaxError, ValueError) as e:
            ap.error(str(e))
        res = run_load_hook(f, a.step, a.stop_time, a.scheme, a.fmu_dir, echo=a.verbose)
        print(describe_run(res, a.fmu_dir))
        if a.plot:
            print(f"wrote {plot_load_run(res, a.plot, a.fmu_dir)}")
        return 0 if res.completed else 3
    if a.derivatives:
        d = None if a.derivatives == "none" else a.derivatives
        print(f"split pair, Python {MASTERS[a.scheme]} master, input derivatives: "
              f"{a.derivatives}, 0..50 s", flush=True)
        for h, kept, t_stop, rms, why in split_pair_table(a.fmu_dir, d, scheme=a.scheme,
                                                          progress=True):
            end = "kept every constraint to" if kept else "crossed a barrier at"
            rms_text = f"RMS z1 over 40..50 s = {rms:.4f} mm" if kept else "RMS z1: -"
            print(f"  h = {h:g} s: {end} t = {t_stop:g} s, {rms_text}"
                  + (f" ({why.splitlines()[0][:120]})" if why else ""), flush=True)
        return 0
    _quick_look(a.fmu_dir, a.verbose)
    return 0
