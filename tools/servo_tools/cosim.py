"""Co-simulation of the servo FMUs (and a load FMU) under three masters, with one system
description for all of them:

* libcosim through libcosimpy (``run_libcosim``),
* ecos through ecospy (``run_ecos``),
* a small Python master over ``fmpy.fmi2.FMU2Slave`` (``run_python``), which either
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
"""
from __future__ import annotations

import argparse
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

# plant outputs -> controller inputs, controller u -> plant u (design/fmus.md)
SERVO_CONNECTIONS = [
    ("plant", "x", "controller", "x_meas"),
    ("plant", "v", "controller", "v_meas"),
    ("plant", "a", "controller", "a_meas"),
    ("plant", "PL", "controller", "PL_meas"),
    ("controller", "u", "plant", "u"),
]
# a load model between the rod motion and the plant's external force input
LOAD_CONNECTIONS = [
    ("plant", "x", "load", "x"),
    ("plant", "v", "load", "v"),
    ("load", "F_load", "plant", "F_load"),
]
# what the tests and figures watch on the controller
MONITORS = [("controller", n) for n in
            ("u", "z1", "z2", "z3", "ka1", "ka2", "ka3", "x_meas", "constraints_ok")]


def servo_system(fmu_dir, load_fmu=None):
    """The plant + controller system (+ the load when its FMU is given)."""
    fmu_dir = Path(fmu_dir)
    fmus = {"plant": str(fmu_dir / "HydraulicServo.fmu"),
            "controller": str(fmu_dir / "TvblfController.fmu")}
    conns = list(SERVO_CONNECTIONS)
    if load_fmu is not None:
        fmus["load"] = str(load_fmu)
        conns += LOAD_CONNECTIONS
    return fmus, conns


@dataclass
class Variable:
    vr: int
    type: str  # Real, Integer, Boolean, String
    causality: str


_MD_CACHE: dict = {}


def variables(fmu_path) -> dict[str, Variable]:
    """name -> Variable of an FMU (cached per path)."""
    key = os.fspath(fmu_path)
    if key not in _MD_CACHE:
        md = read_model_description(key)
        _MD_CACHE[key] = {v.name: Variable(v.valueReference, v.type, v.causality)
                          for v in md.modelVariables}
    return _MD_CACHE[key]


@dataclass
class Result:
    """Samples after each step (t = h, 2h, ..., n h). ``values[(inst, var)]`` is an array;
    for ``run_python`` ``post`` holds the values read after the connection transfer."""
    time: np.ndarray
    values: dict
    post: dict = field(default_factory=dict)
    log: str = ""

    def __getitem__(self, key):
        return self.values[key]


def _check_names(fmus, connections, record, start_values):
    for src, sv, dst, dv in connections:
        for inst, name in ((src, sv), (dst, dv)):
            if name not in variables(fmus[inst]):
                raise KeyError(f"{inst} ({fmus[inst]}) has no variable {name!r}")
    for inst, name in record:
        if name not in variables(fmus[inst]):
            raise KeyError(f"{inst} has no variable {name!r}")
    for inst, vals in (start_values or {}).items():
        for name in vals:
            if name not in variables(fmus[inst]):
                raise KeyError(f"{inst} has no variable {name!r}")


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

    _check_names(fmus, connections, record, start_values)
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

    _check_names(fmus, connections, record, start_values)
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


# ---------------------------------------------------------------------------------------
# the Python reference master

class _Slave:
    def __init__(self, inst, path):
        md = read_model_description(os.fspath(path))
        self.path = os.fspath(path)
        self.dir = extract(self.path)
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=inst)
        self.vars = variables(path)
        self.can_interpolate = bool(md.coSimulation.canInterpolateInputs)
        self.max_output_order = int(md.coSimulation.maxOutputDerivativeOrder or 0)

    def output_derivative(self, name):
        return self.fmu.getRealOutputDerivatives([self.vars[name].vr], [1])[0]

    def set_derivative(self, name, value):
        self.fmu.setRealInputDerivatives([self.vars[name].vr], [1], [value])

    def get(self, name):
        var = self.vars[name]
        return {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger,
                "Boolean": self.fmu.getBoolean}[var.type]([var.vr])[0]

    def set(self, name, value):
        var = self.vars[name]
        {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
         "Boolean": self.fmu.setBoolean}[var.type]([var.vr], [value])


def run_python(fmus, connections, h, n, record, start_values=None, scheme="jacobi",
               order=None, derivatives=None):
    """The same system under a master written here over FMU2Slave.

    ``scheme="jacobi"`` repeats the call sequence of libcosim's fixed-step algorithm:
    initialization mode, one transfer of every connection, exit; then per step: DoStep on
    every component, read every connected output, write the connected inputs. ``Result``
    holds the recorded variables read before the transfer (libcosim's view) and, in
    ``post``, after it (ecos's view).

    ``scheme="gauss-seidel"``: per step, for each component in ``order`` (default: as
    listed), its connected inputs are set from the current outputs, then all components
    step. With the direct-feedthrough components first (the controller, the load) and the
    plant last, the plant applies u(t_k) computed from x(t_k): no lag.

    ``derivatives`` (Real connections into an FMU with ``canInterpolateInputs="true"``;
    after every transfer, first order):

    * ``None``: none (the inputs are held over the step);
    * ``"backward"``: (value now - value at the previous transfer)/h, the slope of the
      samples the master has - what ``fmpy.simulate_fmu(set_input_derivatives=True)`` sets
      from an input table, here from the loop's own past (0 at the first transfer);
    * ``"output"``: the source output's exact derivative (``fmi2GetRealOutputDerivatives``,
      where the source declares ``maxOutputDerivativeOrder`` >= 1), the way OMSimulator
      extrapolates inputs; connections whose source has none stay held.
    """
    if derivatives not in (None, "backward", "output"):
        raise ValueError(f"derivatives = {derivatives!r}: None, 'backward' or 'output'")
    _check_names(fmus, connections, record, start_values)
    slaves = {inst: _Slave(inst, p) for inst, p in fmus.items()}
    try:
        for inst, s in slaves.items():
            s.fmu.instantiate()
            for name, value in (start_values or {}).get(inst, {}).items():
                s.set(name, value)
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()

        previous = {}
        initializing = [True]

        def rate(src, sv, dst, dv, value):
            """The derivative to hand to dst's input dv, or None (held)."""
            if derivatives is None or not slaves[dst].can_interpolate \
                    or slaves[dst].vars[dv].type != "Real":
                return None
            if derivatives == "output":
                # fmi2GetRealOutputDerivatives is not a call of initialization mode
                if slaves[src].max_output_order < 1 or initializing[0]:
                    return None
                return slaves[src].output_derivative(sv)
            key = (dst, dv)
            last = previous.get(key)
            previous[key] = value
            return 0.0 if last is None else (value - last) / h

        def deliver(conns, got):
            rates = [rate(*c, v) for c, v in zip(conns, got)]
            for (_, _, dst, dv), value in zip(conns, got):
                slaves[dst].set(dv, value)
            # after every fmi2SetReal: it ends the derivatives of its input
            for (_, _, dst, dv), d in zip(conns, rates):
                if d is not None:
                    slaves[dst].set_derivative(dv, d)

        def transfer_all():
            got = [slaves[src].get(sv) for src, sv, _, _ in connections]
            deliver(connections, got)

        def feed(dst_inst):
            conns = [c for c in connections if c[2] == dst_inst]
            deliver(conns, [slaves[src].get(sv) for src, sv, _, _ in conns])

        transfer_all()
        initializing[0] = False
        for s in slaves.values():
            s.fmu.exitInitializationMode()
        t = np.empty(n)
        pre = {key: np.empty(n) for key in record}
        post = {key: np.empty(n) for key in record}
        for k in range(n):
            tk = k * h
            if scheme == "gauss-seidel":
                for inst in order or slaves:
                    feed(inst)
            for s in slaves.values():
                s.fmu.doStep(tk, h)
            t[k] = (k + 1) * h
            for key in record:
                pre[key][k] = slaves[key[0]].get(key[1])
            if scheme == "jacobi":
                transfer_all()
            for key in record:
                post[key][k] = slaves[key[0]].get(key[1])
        for s in slaves.values():
            s.fmu.terminate()
        return Result(t, pre, post)
    finally:
        for s in slaves.values():
            try:
                s.fmu.freeInstance()
            except Exception:  # noqa: BLE001 - already freed or never instantiated
                pass


def constraint_report(res: Result, post=False):
    """min over the run of k_ai - |z_i| (i = 1..3) from the controller's monitors, and
    whether constraints_ok stayed true."""
    vals = res.post if post else res.values
    margins = [float(np.min(vals[("controller", f"ka{i}")] - np.abs(vals[("controller", f"z{i}")])))
               for i in (1, 2, 3)]
    ok = bool(np.all(vals[("controller", "constraints_ok")] != 0))
    return margins, ok


def split_pair_run(fmu_dir, h, derivatives=None, scheme="jacobi", t_end=50.0):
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
                       order=["controller", "plant"] if scheme == "gauss-seidel" else None)
    except Exception as e:  # noqa: BLE001 - fmpy raises on the fmi2Discard of a crossing
        return False, float("nan"), float("nan"), str(e)
    ok = r[("controller", "constraints_ok")] != 0
    if not np.all(ok):
        return False, float(r.time[np.argmin(ok)]), float("nan"), ""
    e = r[("controller", "z1")] + r[("plant", "x")] - r[("controller", "x_meas")]
    tail = r.time > 40.0 + 1e-9
    return True, float(r.time[-1]), float(np.sqrt(np.mean(e[tail] ** 2))), ""


def split_pair_table(fmu_dir, derivatives, steps=(1e-3, 2e-3, 5e-3, 6e-3, 6.5e-3, 7e-3, 8e-3,
                                                   1e-2), scheme="jacobi"):
    """The README table's row for one way of handing derivatives over: per step
    (ascending) whether the pair kept its constraints, where it stopped, RMS z1 [mm]."""
    rows = []
    for h in steps:
        kept, t_stop, rms, why = split_pair_run(fmu_dir, h, derivatives, scheme)
        rows.append((h, kept, t_stop, rms * 1e3, why))
    return rows


def main(argv=None) -> int:
    """servo-cosim: a quick look, plant + controller under libcosim and ecos."""
    from .cli import default_fmu_dir

    ap = argparse.ArgumentParser(description="plant + controller co-simulated by libcosim and ecos "
                                             "(1 s at h = 1e-4 s): the constraint margins")
    ap.add_argument("fmu_dir", nargs="?", default=str(default_fmu_dir()))
    ap.add_argument("--derivatives", choices=["none", "backward", "output"],
                    help="instead: the split pair over 0..50 s under the Python Jacobi "
                         "master at 1 ... 10 ms with these input derivatives (README table)")
    ap.add_argument("--scheme", choices=["jacobi", "gauss-seidel"], default="jacobi")
    a = ap.parse_args(argv)
    if a.derivatives:
        d = None if a.derivatives == "none" else a.derivatives
        for h, kept, t_stop, rms, why in split_pair_table(a.fmu_dir, d, scheme=a.scheme):
            print(f"h = {h:g} s: {'kept' if kept else 'crossed'} t = {t_stop:g} s, "
                  f"RMS z1 40..50 s = {rms:.4f} mm {why[:120]}", flush=True)
        return 0
    f, c = servo_system(a.fmu_dir)
    for run in (run_libcosim, run_ecos):
        r = run(f, c, 1e-4, 10000, MONITORS)
        print(run.__name__, "t_end", r.time[-1], "margins", constraint_report(r))
    return 0
